"""imin.cityflow.Engine against CityFlow's own recorded output on its example (data/cityflow_reference/): every
running vehicle's drivable, distance and speed, and every lane's vehicle count, after each of the first 300 steps,
through the Python API."""
import csv
import json
import os
import pathlib

import pytest

import imin.cityflow as cityflow

SOURCE = pathlib.Path(os.environ.get("IMIN_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
EXAMPLE = SOURCE / "data" / "cityflow_example_1x1"


def example_config(tmp_path):
    """CityFlow's example config, with its files found from where they are in this repository."""
    config = json.loads((EXAMPLE / "config.json").read_text())
    config["dir"] = str(EXAMPLE) + "/"
    config["saveReplay"] = False
    path = tmp_path / "config.json"
    path.write_text(json.dumps(config))
    return path


def reference_points():
    """(second, vehicle id) -> (drivable, distance, speed) of CityFlow's example over its first 300 steps."""
    points = {}
    with open(SOURCE / "data" / "cityflow_reference" / "example_1x1_points_300s.csv", newline="") as f:
        for row in csv.DictReader(f):
            points[(int(row["t"]), row["vehicle_id"])] = (row["drivable"], float(row["distance_m"]),
                                                          float(row["speed_mps"]))
    return points


def test_every_point_of_the_first_300_steps_is_cityflows(tmp_path):
    engine = cityflow.Engine(str(example_config(tmp_path)), thread_num=1)
    reference = reference_points()
    assert len(reference) == 46764
    lane_counts = {}  # (second, lane) -> CityFlow's vehicles on the lane
    for (t, _), (drivable, _, _) in reference.items():
        if "_TO_" not in drivable:
            lane_counts[(t, drivable)] = lane_counts.get((t, drivable), 0) + 1
    ours = {}
    for t in range(1, 301):
        engine.next_step()
        for lane, n in engine.get_lane_vehicle_count().items():
            assert n == lane_counts.get((t, lane), 0), (t, lane)
        assert engine.get_current_time() == float(t)
        speeds = engine.get_vehicle_speed()
        distances = engine.get_vehicle_distance()
        vehicles = engine.get_vehicles(include_waiting=False)
        assert len(vehicles) == engine.get_vehicle_count() == len(speeds) == len(distances)
        for v in vehicles:
            ours[(t, v)] = (engine.get_vehicle_info(v)["drivable"], distances[v], speeds[v])
    assert ours.keys() == reference.keys()
    for key, (drivable, distance, speed) in reference.items():
        got = ours[key]
        assert got[0] == drivable, key
        assert abs(got[1] - distance) <= 0.01, key
        assert abs(got[2] - speed) <= 0.01, key


def test_the_lane_views_agree_with_each_other(tmp_path):
    engine = cityflow.Engine(example_config(tmp_path))
    for _ in range(120):
        engine.next_step()
    counts = engine.get_lane_vehicle_count()
    waiting = engine.get_lane_waiting_vehicle_count()
    lanes = engine.get_lane_vehicles()
    speeds = engine.get_vehicle_speed()
    assert counts.keys() == waiting.keys() == lanes.keys()
    assert sum(counts.values()) > 0
    for lane, ids in lanes.items():
        assert len(ids) == counts[lane]
        assert waiting[lane] == sum(1 for v in ids if speeds[v] < 0.1)
        # Front first: each vehicle's leader is the one before it on the lane.
        for front, back in zip(ids, ids[1:]):
            assert engine.get_leader(back) == front
        if ids:
            assert engine.get_vehicle_info(ids[0])["road"] == lane.rsplit("_", 1)[0]


def test_refusals_carry_the_kernels_message(tmp_path):
    with pytest.raises(RuntimeError, match="no-such-config.json"):
        cityflow.Engine(str(tmp_path / "no-such-config.json"))
    with pytest.raises(ValueError, match="cityflow_version 'v3': expected 'current' or '2019'"):
        cityflow.Engine(str(example_config(tmp_path)), cityflow_version="v3")
    engine = cityflow.Engine(str(example_config(tmp_path)))
    with pytest.raises(IndexError, match="vehicle 'flow_0_0' is not running"):
        engine.get_vehicle_info("flow_0_0")


def run_record(engine, steps):
    """Every running vehicle's (id, distance, speed) after each of `steps` steps."""
    record = []
    for _ in range(steps):
        engine.next_step()
        record.append(sorted((v, d, engine.get_vehicle_speed()[v]) for v, d in engine.get_vehicle_distance().items()))
    return record


def test_snapshot_load_and_continue_equal_the_uninterrupted_run_and_reset_gives_it_again(tmp_path):
    engine = cityflow.Engine(str(example_config(tmp_path)))
    first = run_record(engine, 100)
    archive = engine.snapshot()
    uninterrupted = run_record(engine, 100)
    engine.load(archive)
    assert engine.get_current_time() == 100.0
    assert run_record(engine, 100) == uninterrupted
    engine.reset()
    assert engine.get_current_time() == 0.0 and engine.get_vehicle_count() == 0
    assert run_record(engine, 200) == first + uninterrupted
    other = cityflow.Engine(str(example_config(tmp_path)))
    with pytest.raises(ValueError, match="another engine's snapshot"):
        other.load(archive)
