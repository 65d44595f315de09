"""imin: learning to simulate from sparse trajectory data (https://github.com/ - see README.md).

imin.cityflow is a drop-in for CityFlow's Python module (`import imin.cityflow as cityflow`)."""
