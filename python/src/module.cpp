// imin._core: the C++ side of the Python package `imin` (python/imin/). The GIL is released while stepping.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "cityflow_engine.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_core, m) {
  m.doc() = "imin's simulation kernel from Python (the package imin wraps it)";
  py::class_<imin_python::CityflowEngine::Archive>(m, "Archive",
                                                   "A snapshot of an engine's run (Engine.snapshot), kept in memory");
  py::class_<imin_python::CityflowEngine>(m, "CityflowEngine")
      .def(py::init<const std::string&, int, const std::string&>(), py::arg("config_file"), py::arg("thread_num") = 1,
           py::arg("cityflow_version") = "current")
      .def("next_step", &imin_python::CityflowEngine::next_step, py::call_guard<py::gil_scoped_release>())
      .def("get_current_time", &imin_python::CityflowEngine::get_current_time)
      .def("get_vehicle_count", &imin_python::CityflowEngine::get_vehicle_count)
      .def("get_vehicles", &imin_python::CityflowEngine::get_vehicles, py::arg("include_waiting") = false)
      .def("get_lane_vehicle_count", &imin_python::CityflowEngine::get_lane_vehicle_count)
      .def("get_lane_waiting_vehicle_count", &imin_python::CityflowEngine::get_lane_waiting_vehicle_count)
      .def("get_lane_vehicles", &imin_python::CityflowEngine::get_lane_vehicles)
      .def("get_vehicle_speed", &imin_python::CityflowEngine::get_vehicle_speed)
      .def("get_vehicle_distance", &imin_python::CityflowEngine::get_vehicle_distance)
      .def("get_vehicle_info", &imin_python::CityflowEngine::get_vehicle_info, py::arg("vehicle_id"))
      .def("get_leader", &imin_python::CityflowEngine::get_leader, py::arg("vehicle_id"))
      .def("snapshot", &imin_python::CityflowEngine::snapshot)
      .def("load", &imin_python::CityflowEngine::load, py::arg("archive"))
      .def("reset", &imin_python::CityflowEngine::reset, py::arg("seed") = false);
}
