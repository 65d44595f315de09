// The one file of the kernel that includes SUNDIALS. Measured pitfalls of Debian's SUNDIALS 6.4.1 handled here
// (DESIGN.md section 3): its own N_Vector is unoptimised, so ours is used, with fused operations over kernel
// memory; the first ERKStepEvolve allocates, so it is taken in the constructor; a control change needs
// ERKStepReset or the cached f(t_n, y_n) goes stale, so every interval starts with one; classic RK4 (c[3] = 1,
// not FSAL) is mistaken for FSAL unless a post-step function is registered, so one (the v >= 0 clamp) always is.
#include "dynamics/integrator.hpp"

#include <arkode/arkode_erkstep.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_nvector.h>

#include <cmath>
#include <cstdlib>
#include <cstring>

#include "dynamics/ideal_rk4.hpp"
#include "hal/fatal.hpp"

namespace kernel {
namespace {

// Content of a kernel N_Vector: three blocks (route, speed, acceleration) of `capacity` doubles, of which the
// first `*count` of each are in use. Every operation touches only those.
struct Content {
  double* data = nullptr;
  sunindextype capacity = 0;
  const std::uint32_t* count = nullptr;
  bool owns_data = false;
};

Content* content(N_Vector v) { return static_cast<Content*>(v->content); }

// Calls f(block_pointer_offset, length) for each of the three used blocks.
template <class F>
void for_blocks(N_Vector v, F&& f) {
  const Content* c = content(v);
  const sunindextype n = *c->count;
  for (int b = 0; b < 3; ++b) f(b * c->capacity, n);
}

double* data(N_Vector v) { return content(v)->data; }

N_Vector_ID get_id(N_Vector) { return SUNDIALS_NVEC_CUSTOM; }

N_Vector clone_empty(N_Vector w) {
  N_Vector v = N_VNewEmpty(w->sunctx);
  if (v == nullptr) return nullptr;
  N_VCopyOps(w, v);
  auto* c = static_cast<Content*>(std::malloc(sizeof(Content)));
  *c = *content(w);
  c->data = nullptr;
  c->owns_data = false;
  v->content = c;
  return v;
}

N_Vector clone(N_Vector w) {
  N_Vector v = clone_empty(w);
  if (v == nullptr) return nullptr;
  Content* c = content(v);
  c->data = static_cast<double*>(std::calloc(static_cast<std::size_t>(3 * c->capacity), sizeof(double)));
  c->owns_data = true;
  return v;
}

void destroy(N_Vector v) {
  if (v == nullptr) return;
  if (Content* c = content(v)) {
    if (c->owns_data) std::free(c->data);
    std::free(c);
  }
  v->content = nullptr;
  N_VFreeEmpty(v);
}

sunindextype get_length(N_Vector v) { return 3 * content(v)->capacity; }
double* get_array(N_Vector v) { return data(v); }
void set_array(double* d, N_Vector v) { content(v)->data = d; }

void linear_sum(double a, N_Vector x, double b, N_Vector y, N_Vector z) {
  const double* xd = data(x);
  const double* yd = data(y);
  double* zd = data(z);
  for_blocks(z, [&](sunindextype o, sunindextype n) {
    for (sunindextype i = o; i < o + n; ++i) zd[i] = a * xd[i] + b * yd[i];
  });
}
void const_fill(double c, N_Vector z) {
  double* zd = data(z);
  for_blocks(z, [&](sunindextype o, sunindextype n) {
    for (sunindextype i = o; i < o + n; ++i) zd[i] = c;
  });
}
void prod(N_Vector x, N_Vector y, N_Vector z) {
  const double* xd = data(x);
  const double* yd = data(y);
  double* zd = data(z);
  for_blocks(z, [&](sunindextype o, sunindextype n) {
    for (sunindextype i = o; i < o + n; ++i) zd[i] = xd[i] * yd[i];
  });
}
void div(N_Vector x, N_Vector y, N_Vector z) {
  const double* xd = data(x);
  const double* yd = data(y);
  double* zd = data(z);
  for_blocks(z, [&](sunindextype o, sunindextype n) {
    for (sunindextype i = o; i < o + n; ++i) zd[i] = xd[i] / yd[i];
  });
}
void scale(double c, N_Vector x, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  if (xd == zd && c == 1.0) return;
  for_blocks(z, [&](sunindextype o, sunindextype n) {
    if (c == 1.0 && xd != zd) {  // ERKStep's many copies
      std::memcpy(zd + o, xd + o, static_cast<std::size_t>(n) * sizeof(double));
      return;
    }
    for (sunindextype i = o; i < o + n; ++i) zd[i] = c * xd[i];
  });
}
void abs_value(N_Vector x, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  for_blocks(z, [&](sunindextype o, sunindextype n) {
    for (sunindextype i = o; i < o + n; ++i) zd[i] = std::fabs(xd[i]);
  });
}
void inv(N_Vector x, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  for_blocks(z, [&](sunindextype o, sunindextype n) {
    for (sunindextype i = o; i < o + n; ++i) zd[i] = 1.0 / xd[i];
  });
}
void add_const(N_Vector x, double b, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  for_blocks(z, [&](sunindextype o, sunindextype n) {
    for (sunindextype i = o; i < o + n; ++i) zd[i] = xd[i] + b;
  });
}
double dot(N_Vector x, N_Vector y) {
  const double* xd = data(x);
  const double* yd = data(y);
  double sum = 0.0;
  for_blocks(x, [&](sunindextype o, sunindextype n) {
    for (sunindextype i = o; i < o + n; ++i) sum += xd[i] * yd[i];
  });
  return sum;
}
double max_norm(N_Vector x) {
  const double* xd = data(x);
  double m = 0.0;
  for_blocks(x, [&](sunindextype o, sunindextype n) {
    for (sunindextype i = o; i < o + n; ++i) m = std::fmax(m, std::fabs(xd[i]));
  });
  return m;
}
// The weighted sum of squares. With fixed steps ERKStep uses its root only for arkEvolve's "too much accuracy"
// check (uround * norm > 1, a blow-up of the state), never for a result, so it is summed in four interleaved
// partial sums, which vectorise, rather than in one chain: the state is bit for bit the same, the norm may differ
// in its last bits.
double wsqrsum(N_Vector x, N_Vector w) {
  const double* xd = data(x);
  const double* wd = data(w);
  double partial[4] = {0.0, 0.0, 0.0, 0.0};
  for_blocks(x, [&](sunindextype o, sunindextype n) {
    sunindextype i = o;
    for (; i + 4 <= o + n; i += 4) {
      for (int k = 0; k < 4; ++k) {
        const double p = xd[i + k] * wd[i + k];
        partial[k] += p * p;
      }
    }
    for (; i < o + n; ++i) {
      const double p = xd[i] * wd[i];
      partial[0] += p * p;
    }
  });
  return (partial[0] + partial[1]) + (partial[2] + partial[3]);
}
double wrms_norm(N_Vector x, N_Vector w) {
  const double used = 3.0 * static_cast<double>(*content(x)->count);
  return used > 0.0 ? std::sqrt(wsqrsum(x, w) / used) : 0.0;
}
double min_value(N_Vector x) {
  const double* xd = data(x);
  double m = HUGE_VAL;
  for_blocks(x, [&](sunindextype o, sunindextype n) {
    for (sunindextype i = o; i < o + n; ++i) m = std::fmin(m, xd[i]);
  });
  return m;
}
void compare(double c, N_Vector x, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  for_blocks(z, [&](sunindextype o, sunindextype n) {
    for (sunindextype i = o; i < o + n; ++i) zd[i] = std::fabs(xd[i]) >= c ? 1.0 : 0.0;
  });
}
booleantype inv_test(N_Vector x, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  bool ok = true;
  for_blocks(z, [&](sunindextype o, sunindextype n) {
    for (sunindextype i = o; i < o + n; ++i) {
      if (xd[i] == 0.0) {
        ok = false;
      } else {
        zd[i] = 1.0 / xd[i];
      }
    }
  });
  return ok ? SUNTRUE : SUNFALSE;
}
// z = sum_k c[k] * X[k], fused in one pass (the stage combinations of ERKStep). The operand pointers are
// hoisted and the common term counts unrolled so that the loops vectorise.
int linear_combination(int count, double* c, N_Vector* X, N_Vector z) {
  constexpr int kMaxTerms = 8;
  if (count > kMaxTerms) {
    // Not used by classic RK4; kept general and simple.
    linear_sum(c[0], X[0], 0.0, X[0], z);
    for (int k = 1; k < count; ++k) linear_sum(1.0, z, c[k], X[k], z);
    return 0;
  }
  const double* x[kMaxTerms];
  for (int k = 0; k < count; ++k) x[k] = data(X[k]);
  double* zd = data(z);
  for_blocks(z, [&](sunindextype o, sunindextype n) {
    const sunindextype end = o + n;
    switch (count) {
      case 1:
        for (sunindextype i = o; i < end; ++i) zd[i] = c[0] * x[0][i];
        break;
      case 2:
        for (sunindextype i = o; i < end; ++i) zd[i] = c[0] * x[0][i] + c[1] * x[1][i];
        break;
      case 3:
        for (sunindextype i = o; i < end; ++i) zd[i] = c[0] * x[0][i] + c[1] * x[1][i] + c[2] * x[2][i];
        break;
      case 4:
        for (sunindextype i = o; i < end; ++i) {
          zd[i] = c[0] * x[0][i] + c[1] * x[1][i] + c[2] * x[2][i] + c[3] * x[3][i];
        }
        break;
      case 5:
        for (sunindextype i = o; i < end; ++i) {
          zd[i] = c[0] * x[0][i] + c[1] * x[1][i] + c[2] * x[2][i] + c[3] * x[3][i] + c[4] * x[4][i];
        }
        break;
      default:
        for (sunindextype i = o; i < end; ++i) {
          double sum = c[0] * x[0][i];
          for (int k = 1; k < count; ++k) sum += c[k] * x[k][i];
          zd[i] = sum;
        }
    }
  });
  return 0;
}

// Z[k] = a[k] * x + Y[k], for every k, in one pass.
int scale_add_multi(int count, double* a, N_Vector x, N_Vector* Y, N_Vector* Z) {
  const double* xd = data(x);
  for_blocks(x, [&](sunindextype o, sunindextype n) {
    for (sunindextype i = o; i < o + n; ++i) {
      for (int k = 0; k < count; ++k) data(Z[k])[i] = a[k] * xd[i] + data(Y[k])[i];
    }
  });
  return 0;
}

N_Vector make_vector(SUNContext context, double* memory, sunindextype capacity, const std::uint32_t* count) {
  N_Vector v = N_VNewEmpty(context);
  IMIN_ASSERT(v != nullptr, "SUNDIALS call failed");
  v->ops->nvgetvectorid = get_id;
  v->ops->nvclone = clone;
  v->ops->nvcloneempty = clone_empty;
  v->ops->nvdestroy = destroy;
  v->ops->nvgetarraypointer = get_array;
  v->ops->nvsetarraypointer = set_array;
  v->ops->nvgetlength = get_length;
  v->ops->nvlinearsum = linear_sum;
  v->ops->nvconst = const_fill;
  v->ops->nvprod = prod;
  v->ops->nvdiv = div;
  v->ops->nvscale = scale;
  v->ops->nvabs = abs_value;
  v->ops->nvinv = inv;
  v->ops->nvaddconst = add_const;
  v->ops->nvdotprod = dot;
  v->ops->nvmaxnorm = max_norm;
  v->ops->nvwrmsnorm = wrms_norm;
  v->ops->nvmin = min_value;
  v->ops->nvcompare = compare;
  v->ops->nvinvtest = inv_test;
  v->ops->nvlinearcombination = linear_combination;
  v->ops->nvscaleaddmulti = scale_add_multi;
  v->ops->nvdotprodlocal = dot;
  v->ops->nvmaxnormlocal = max_norm;
  v->ops->nvminlocal = min_value;
  v->ops->nvwsqrsumlocal = wsqrsum;
  auto* c = static_cast<Content*>(std::malloc(sizeof(Content)));
  *c = Content{memory, capacity, count, false};
  v->content = c;
  return v;
}

}  // namespace

struct Integrator::Impl {
  const Model* model = nullptr;
  SUNContext context = nullptr;
  N_Vector y = nullptr;
  void* erk = nullptr;
  std::uint32_t capacity = 0;
  std::uint32_t count = 0;           // vehicles in use, read by every vector operation
  const double* control = nullptr;   // per vehicle: jerk (ideal) or commanded acceleration (lagged)
  double* warmup_memory = nullptr;
  double step_s = 1.0;
  bool weights_set = false;
  IdealPath ideal = IdealPath::fused;
};

namespace {

// dy/dt of every vehicle: d(route)/dt = v, dv/dt = a (ideal) or a - resistance (lagged), da/dt = jerk (ideal) or
// (command - a) / lag (lagged).
int right_hand_side(double, N_Vector y, N_Vector ydot, void* user) {
  const auto* impl = static_cast<const Integrator::Impl*>(user);
  const std::uint32_t n = impl->count;
  const sunindextype cap = impl->capacity;
  const double* s = data(y);
  const double* v = s + cap;
  const double* a = s + 2 * cap;
  double* ds = data(ydot);
  double* dv = ds + cap;
  double* da = ds + 2 * cap;
  const double* u = impl->control;
  if (impl->model->dynamics == DynamicsMode::ideal) {
    for (std::uint32_t i = 0; i < n; ++i) {
      ds[i] = v[i];
      dv[i] = a[i];
      da[i] = u[i];
    }
  } else {
    const LaggedDynamics& lag = impl->model->lagged;
    const double inverse_lag = 1.0 / lag.actuator_lag_s;
    for (std::uint32_t i = 0; i < n; ++i) {
      const double moving = v[i] > 0.0 ? 1.0 : 0.0;
      ds[i] = v[i];
      dv[i] = a[i] - moving * (lag.rolling_resistance_mps2 + lag.air_drag_per_m * v[i] * v[i]);
      da[i] = (u[i] - a[i]) * inverse_lag;
    }
  }
  return 0;
}

// After every step: speeds never go below zero (also the 6.4.1 FSAL workaround, see the file comment).
// The error weights of an adaptive method, unused with a fixed step: set to one once, then left alone, which saves
// ERKStep four passes over the vector per step.
int unit_error_weights(N_Vector, N_Vector ewt, void* user) {
  auto* impl = static_cast<Integrator::Impl*>(user);
  if (!impl->weights_set) {
    const std::uint32_t used = impl->count;
    impl->count = impl->capacity;
    const_fill(1.0, ewt);
    impl->count = used;
    impl->weights_set = true;
  }
  return 0;
}

int clamp_speed(double, N_Vector y, void* user) {
  const auto* impl = static_cast<const Integrator::Impl*>(user);
  double* v = data(y) + impl->capacity;
  for (std::uint32_t i = 0; i < impl->count; ++i) v[i] = v[i] < 0.0 ? 0.0 : v[i];
  return 0;
}

}  // namespace

Integrator::Integrator(const Model& model, std::uint32_t capacity, IdealPath ideal) : impl_(new Impl) {
  impl_->model = &model;
  impl_->ideal = ideal;
  impl_->capacity = capacity == 0 ? 1 : capacity;
  impl_->step_s = static_cast<double>(model.interval_ms) / 1000.0 / static_cast<double>(model.substeps);
  IMIN_ASSERT(SUNContext_Create(nullptr, &impl_->context) == 0, "SUNDIALS call failed");
  impl_->warmup_memory = static_cast<double*>(std::calloc(3 * impl_->capacity + impl_->capacity, sizeof(double)));
  impl_->y = make_vector(impl_->context, impl_->warmup_memory, impl_->capacity, &impl_->count);
  impl_->erk = ERKStepCreate(right_hand_side, 0.0, impl_->y, impl_->context);
  IMIN_ASSERT(impl_->erk != nullptr, "SUNDIALS call failed");
  double c[4] = {0.0, 0.5, 0.5, 1.0};
  double A[16] = {0, 0, 0, 0, 0.5, 0, 0, 0, 0, 0.5, 0, 0, 0, 0, 1.0, 0};
  double b[4] = {1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0};
  ARKodeButcherTable table = ARKodeButcherTable_Create(4, 4, 0, c, A, b, nullptr);
  IMIN_ASSERT(ERKStepSetTable(impl_->erk, table) == 0, "SUNDIALS call failed");
  ARKodeButcherTable_Free(table);
  IMIN_ASSERT(ERKStepSetFixedStep(impl_->erk, impl_->step_s) == 0, "SUNDIALS call failed");
  IMIN_ASSERT(ERKStepSetUserData(impl_->erk, impl_) == 0, "SUNDIALS call failed");
  IMIN_ASSERT(ERKStepSetPostprocessStepFn(impl_->erk, clamp_speed) == 0, "SUNDIALS call failed");
  IMIN_ASSERT(ERKStepSetMaxNumSteps(impl_->erk, -1) == 0, "SUNDIALS call failed");
  IMIN_ASSERT(ERKStepWFtolerances(impl_->erk, unit_error_weights) == 0, "SUNDIALS call failed");
  // The cheapest interpolant (nothing here asks for output between steps): Lagrange of degree 0.
  IMIN_ASSERT(ERKStepSetInterpolantType(impl_->erk, ARK_INTERP_LAGRANGE) == 0, "SUNDIALS call failed");
  IMIN_ASSERT(ERKStepSetInterpolantDegree(impl_->erk, 0) == 0, "SUNDIALS call failed");
  // The warm-up: one vehicle at rest, one step; this is the call that allocates SUNDIALS' workspace.
  impl_->count = 1;
  impl_->control = impl_->warmup_memory + 3 * impl_->capacity;
  double t = 0.0;
  IMIN_ASSERT(ERKStepEvolve(impl_->erk, impl_->step_s, impl_->y, &t, ARK_ONE_STEP) >= 0, "SUNDIALS call failed");
  impl_->count = 0;
}

Integrator::~Integrator() {
  ERKStepFree(&impl_->erk);
  destroy(impl_->y);
  std::free(impl_->warmup_memory);
  SUNContext_Free(&impl_->context);
  delete impl_;
}

void Integrator::advance(std::span<double> dynamics, std::uint32_t count, std::span<const double> control,
                         double t0_s) {
  if (count == 0) return;
  IMIN_ASSERT(count <= impl_->capacity && dynamics.size() >= 3u * impl_->capacity, "SUNDIALS call failed");
  if (impl_->model->dynamics == DynamicsMode::ideal && impl_->ideal == IdealPath::fused) {
    const std::size_t cap = impl_->capacity;
    advance_ideal_rk4(dynamics.data(), dynamics.data() + cap, dynamics.data() + 2 * cap, control.data(), count,
                      impl_->step_s, impl_->model->substeps);
    return;
  }
  impl_->count = count;
  impl_->control = control.data();
  content(impl_->y)->data = dynamics.data();
  IMIN_ASSERT(ERKStepReset(impl_->erk, t0_s, impl_->y) == 0, "SUNDIALS call failed");
  double t = t0_s;
  for (std::uint32_t k = 0; k < impl_->model->substeps; ++k) {
    const double target = t0_s + impl_->step_s * static_cast<double>(k + 1);
    IMIN_ASSERT(ERKStepEvolve(impl_->erk, target, impl_->y, &t, ARK_ONE_STEP) >= 0, "SUNDIALS call failed");
  }
}

long Integrator::rhs_evaluations() const {
  long evaluations = 0;
  ERKStepGetNumRhsEvals(impl_->erk, &evaluations);
  return evaluations;
}

}  // namespace kernel
