// Drives the paper's pre-release CityFlow (the compiled module of wingsweihua/gym-cityflow-car, namespace
// CitySimulator) outside Python, as the paper's environment did (gym_citycar/envs/citycar_env.py): the signal
// plan's phases set after every step for the new second; with `env`, before each step the environment's
// description calls in its order, then every vehicle on a lane gets max(its next speed, 0) set. The module is
// loaded with stub CPython and Boost symbols and its hidden C++ functions are called at their offsets (offsets.h,
// made from `nm`). Prints, for t = 0..steps, every running vehicle as the description saw it:
// t, vehicle, lane (LINK on a lane link), distance on it, speed, held leader, held gap, next speed.
// Usage: harness <module.so> <config.json> <signal_plan.txt> <steps> <env|free>
#include <dlfcn.h>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>
#include "offsets.h"
using MapSD = std::map<std::string, double>;
using MapSI = std::map<std::string, int>;
using MapLanes = std::map<std::string, std::vector<std::string>>;
using MapSS = std::map<std::string, std::string>;
int main(int argc, char** argv) {
  if (argc != 6) {
    std::fprintf(stderr, "usage: harness <module.so> <config.json> <signal_plan.txt> <steps> <env|free>\n");
    return 2;
  }
  if (!dlopen("libpystub.so", RTLD_NOW | RTLD_GLOBAL)) { std::fprintf(stderr, "pystub: %s\n", dlerror()); return 1; }
  void* h = dlopen(argv[1], RTLD_NOW | RTLD_GLOBAL);
  if (!h) { std::fprintf(stderr, "%s: %s\n", argv[1], dlerror()); return 1; }
  Dl_info info;
  dladdr(dlsym(h, "PyInit_cityflow"), &info);
  char* base = static_cast<char*>(info.dli_fbase);
  auto at = [&](unsigned long off) { return static_cast<void*>(base + off); };
  auto ctor = reinterpret_cast<void (*)(void*, const std::string&, int)>(at(OFF_CTOR));
  auto step = reinterpret_cast<void (*)(void*)>(at(OFF_NEXTSTEP));
  auto speed = reinterpret_cast<MapSD (*)(const void*)>(at(OFF_SPEED));
  auto dist = reinterpret_cast<MapSD (*)(const void*)>(at(OFF_DIST));
  auto nexts = reinterpret_cast<MapSD (*)(const void*)>(at(OFF_NEXTSPEED));
  auto prio = reinterpret_cast<MapSI (*)(const void*)>(at(OFF_PRIORITY));
  auto lanes = reinterpret_cast<MapLanes (*)(void*)>(at(OFF_LANEVEH));
  auto now = reinterpret_cast<double (*)(const void*)>(at(OFF_TIME));
  auto leaders = reinterpret_cast<MapSS (*)(const void*)>(at(OFF_LEADER));
  auto gaps = reinterpret_cast<MapSD (*)(const void*)>(at(OFF_GAP));
  auto set_speed = reinterpret_cast<void (*)(void*, int, double)>(at(OFF_SETSPEED));
  auto set_phase = reinterpret_cast<void (*)(void*, const std::string&, int)>(at(OFF_SETPHASE));
  // The signal plan: a header of intersection ids, then one row of phases per second.
  std::ifstream plan_file(argv[3]);
  std::string line;
  std::getline(plan_file, line);
  std::vector<std::string> ids;
  { std::stringstream ss(line); for (std::string c; ss >> c;) ids.push_back(c); }
  std::vector<std::vector<int>> plan;
  while (std::getline(plan_file, line)) { std::stringstream ss(line); std::vector<int> r; for (int p; ss >> p;) r.push_back(p); if (!r.empty()) plan.push_back(r); }
  void* eng = std::aligned_alloc(64, 1 << 22);
  ctor(eng, std::string(argv[2]), 1);
  const int steps = std::atoi(argv[4]);
  const bool env = std::string(argv[5]) == "env";
  auto set_signals = [&] {
    const auto t = static_cast<std::size_t>(now(eng));
    const std::vector<int>& row = t == plan.size() ? plan[t - 1] : plan[t];
    for (std::size_t k = 0; k < ids.size(); ++k) set_phase(eng, ids[k], row[k]);
  };
  set_signals();
  for (int s = 0; s <= steps; ++s) {
    // The environment's description, in its order of calls (some of them search leaders and keep what they find).
    MapLanes lv = lanes(eng);
    MapSD sp = speed(eng), di = dist(eng), gp = gaps(eng);
    MapSS ld = leaders(eng);
    MapSD ns = nexts(eng);
    MapSI pr = prio(eng);
    const double t = now(eng);
    std::map<std::string, std::string> where;
    for (auto& [lane, vs] : lv) for (auto& v : vs) where[v] = lane;
    for (auto& [v, x] : sp) {
      std::printf("%g,%s,%s,%.6f,%.6f,%s,%.6f,%.6f\n", t, v.c_str(), where.count(v) ? where[v].c_str() : "LINK", di[v], x,
                  ld[v].c_str(), gp[v], ns[v]);
    }
    if (s == steps) break;
    if (env) {
      for (auto& [lane, vs] : lv) for (auto& v : vs) set_speed(eng, pr[v], ns[v] > 0 ? ns[v] : 0.0);
    }
    step(eng);
    set_signals();
  }
  std::fflush(stdout);
  std::_Exit(0);
}
