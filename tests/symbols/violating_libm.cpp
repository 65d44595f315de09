// The symbol rule's negative control: a library that calls libm's exp, log1pf and hypot, which the rule must
// refuse, naming each (tests/CMakeLists.txt, symbols.libm_rule_refuses_a_violating_library).
#include <cmath>

double violating_exp(double x) { return std::exp(x); }
float violating_log1p(float x) { return std::log1p(x); }
double violating_hypot(double x, double y) { return std::hypot(x, y); }
