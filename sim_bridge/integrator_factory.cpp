#include "sim_bridge/integrator_factory.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

#include <SimTKsimbody.h>

namespace tvmpc::sim {

std::string IntegratorMethodName(IntegratorMethod method) {
  switch (method) {
    case IntegratorMethod::kCpodes: return "cpodes";
    case IntegratorMethod::kRungeKuttaMerson: return "runge_kutta_merson";
    case IntegratorMethod::kRungeKutta3: return "runge_kutta_3";
    case IntegratorMethod::kRungeKutta2: return "runge_kutta_2";
    case IntegratorMethod::kExplicitEuler: return "explicit_euler";
    case IntegratorMethod::kSemiExplicitEuler: return "semi_explicit_euler";
    case IntegratorMethod::kSemiExplicitEuler2: return "semi_explicit_euler2";
    case IntegratorMethod::kVerlet: return "verlet";
  }
  return "unknown";
}

bool IntegratorMethodFromName(const std::string& name, IntegratorMethod* method) {
  for (int m = 0; m <= static_cast<int>(IntegratorMethod::kVerlet); ++m) {
    if (IntegratorMethodName(static_cast<IntegratorMethod>(m)) == name) {
      *method = static_cast<IntegratorMethod>(m);
      return true;
    }
  }
  return false;
}

std::string IntegratorConfigProblem(const IntegratorConfig& config, double tick_s) {
  const std::string name = IntegratorMethodName(config.method);
  if (!std::isfinite(config.fixed_step_s) || config.fixed_step_s < 0.0) return "a fixed step >= 0 s";
  if (config.fixed_step_s == 0.0) {
    return RequiresFixedStep(config.method) ? "a positive fixed step for method " + name : "";
  }
  if (!SupportsFixedStep(config.method)) return "0 for method " + name + " (variable step only)";
  const double steps = tick_s / config.fixed_step_s;
  if (steps < 1.0 - 1e-9 || std::abs(steps - std::round(steps)) > 1e-6 * steps) {
    return "a fixed step that divides time.tick_s into a whole number of steps";
  }
  if (!(config.accuracy > 0.0)) return "a positive accuracy";
  return "";
}

bool ParseIntegratorSpec(const std::string& spec, double tick_s, IntegratorConfig* config, std::string* error) {
  std::vector<std::string> parts;
  size_t start = 0;
  while (true) {
    const size_t colon = spec.find(':', start);
    parts.push_back(spec.substr(start, colon == std::string::npos ? std::string::npos : colon - start));
    if (colon == std::string::npos) break;
    start = colon + 1;
  }
  IntegratorConfig c = *config;
  if (parts.size() > 4 || !IntegratorMethodFromName(parts[0], &c.method)) {
    *error = "'" + spec + "' is not METHOD[:FIXED_STEP_S[:ACCURACY[:implicit|explicit]]] with a known method";
    return false;
  }
  if (parts.size() > 3) {
    if (parts[3] != "implicit" && parts[3] != "explicit") {
      *error = "'" + spec + "': the contact damping is 'implicit' or 'explicit', not '" + parts[3] + "'";
      return false;
    }
    c.implicit_contact_damping = parts[3] == "implicit";
  }
  c.fixed_step_s = 0.0;
  try {
    if (parts.size() > 1) c.fixed_step_s = std::stod(parts[1]);
    if (parts.size() > 2 && !parts[2].empty()) c.accuracy = std::stod(parts[2]);
  } catch (const std::exception&) {
    *error = "'" + spec + "': the step and accuracy must be numbers";
    return false;
  }
  const std::string problem = IntegratorConfigProblem(c, tick_s);
  if (!problem.empty()) {
    *error = "'" + spec + "': expected " + problem;
    return false;
  }
  *config = c;
  return true;
}

bool RequiresFixedStep(IntegratorMethod method) { return method == IntegratorMethod::kSemiExplicitEuler; }

bool SupportsFixedStep(IntegratorMethod method) { return method != IntegratorMethod::kCpodes; }

std::unique_ptr<SimTK::Integrator> MakeIntegrator(const SimTK::System& system, const IntegratorConfig& config) {
  namespace st = SimTK;
  const bool fixed = config.fixed_step_s > 0.0;
  if (fixed && !SupportsFixedStep(config.method)) {
    throw std::invalid_argument("integrator " + IntegratorMethodName(config.method) + " cannot run at a fixed step");
  }
  if (!fixed && RequiresFixedStep(config.method)) {
    throw std::invalid_argument("integrator " + IntegratorMethodName(config.method) + " needs fixed_step_s > 0");
  }
  std::unique_ptr<st::Integrator> integ;
  switch (config.method) {
    case IntegratorMethod::kCpodes:
      integ = std::make_unique<st::CPodesIntegrator>(system, st::CPodes::BDF, st::CPodes::Newton);
      break;
    case IntegratorMethod::kRungeKuttaMerson: integ = std::make_unique<st::RungeKuttaMersonIntegrator>(system); break;
    case IntegratorMethod::kRungeKutta3: integ = std::make_unique<st::RungeKutta3Integrator>(system); break;
    case IntegratorMethod::kRungeKutta2: integ = std::make_unique<st::RungeKutta2Integrator>(system); break;
    case IntegratorMethod::kExplicitEuler: integ = std::make_unique<st::ExplicitEulerIntegrator>(system); break;
    case IntegratorMethod::kSemiExplicitEuler:
      integ = std::make_unique<st::SemiExplicitEulerIntegrator>(system, config.fixed_step_s);
      break;
    case IntegratorMethod::kSemiExplicitEuler2:
      integ = std::make_unique<st::SemiExplicitEuler2Integrator>(system);
      break;
    case IntegratorMethod::kVerlet: integ = std::make_unique<st::VerletIntegrator>(system); break;
  }
  if (!integ) throw std::invalid_argument("unknown integrator method");
  integ->setAccuracy(config.accuracy);
  integ->setAllowInterpolation(false);
  if (fixed) {
    integ->setFixedStepSize(config.fixed_step_s);
  } else {
    if (config.max_step_s > 0.0) integ->setMaximumStepSize(config.max_step_s);
    if (config.initial_step_s > 0.0) integ->setInitialStepSize(config.initial_step_s);
  }
  return integ;
}

}  // namespace tvmpc::sim
