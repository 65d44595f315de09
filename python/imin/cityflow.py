"""CityFlow's Python API on imin's kernel: `import imin.cityflow as cityflow`, then `cityflow.Engine(config_file)`.

The `cityflow` driver reproduces CityFlow 81ee0f4 point for point (cityflow_version="current") or the 2019
pre-release build that made the paper's data (cityflow_version="2019"). Calls built so far: next_step,
get_current_time, get_vehicle_count, get_vehicles, get_lane_vehicle_count, get_lane_waiting_vehicle_count,
get_lane_vehicles, get_vehicle_speed, get_vehicle_distance, get_vehicle_info (running, speed, distance, drivable,
road), get_leader, snapshot and load (in memory), reset."""
from imin import _core


class Engine(_core.CityflowEngine):
    """A CityFlow config (config.json) run by imin; the same constructor as cityflow.Engine, plus the rules."""

    def __init__(self, config_file, thread_num=1, cityflow_version="current"):
        super().__init__(str(config_file), thread_num, cityflow_version)
