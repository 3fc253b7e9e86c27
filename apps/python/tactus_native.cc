// tactus_native: in-process bindings (pybind11) of the computations a user reaches for
// without a daemon: the PUMA's forward and inverse kinematics and Jacobian, a fuzzy
// controller, fixed-point and reconfiguration plans, and a lockstep scenario with its summary. Glue only: each function calls the
// library as the CLI does (docs/python.md, "In-process bindings"). Arrays cross as Python
// sequences, not through pybind11's Eigen caster: Debian's pybind11 2.10 predates NumPy 2,
// whose C API its caster calls (a crash on numpy 2.x); tactus.native makes them numpy.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <map>
#include <string>
#include <vector>

#include "tactus/app/scenario.h"
#include "tactus/contact/grasp.h"
#include "tactus/config/data_path.h"
#include "tactus/core/error.h"
#include "tactus/fuzzy/engine.h"
#include "tactus/fuzzy/load.h"
#include "tactus/kinematics/forward_kinematics.h"
#include "tactus/kinematics/inverse_kinematics.h"
#include "tactus/kinematics/puma560_model.h"
#include "tactus/planning/manipulation.h"

namespace py = pybind11;

namespace tactus {
namespace {

std::string Data(const std::string& relative) {
  return config::DataPath(relative, TACTUS_SOURCE_DIR, TACTUS_INSTALL_DATA_DIR);
}

// One arm of the bench: models/puma560.urdf from its station to its fingertip (SI).
class Arm {
 public:
  explicit Arm(const std::string& urdf)
      : model_(kinematics::Puma560Model::FromUrdfFile(urdf.empty() ? Data("models/puma560.urdf")
                                                                   : urdf)) {}

  using Joints = std::array<double, 6>;
  using Matrix4 = std::array<std::array<double, 4>, 4>;
  using Matrix6 = std::array<std::array<double, 6>, 6>;

  Matrix4 Fk(const Joints& q) const {
    const Eigen::Matrix4d X = kinematics::ForwardKinematics(model_, ToVector(q)).matrix();
    Matrix4 out{};
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) out[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)] = X(r, c);
    return out;
  }
  Matrix6 SpatialJacobian(const Joints& q) const {
    const Jacobian6 J = kinematics::SpatialJacobian(model_, ToVector(q));
    Matrix6 out{};
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < 6; ++c) out[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)] = J(r, c);
    return out;
  }
  // Every solution, sorted by branch: q, branch name, within limits, near singular.
  std::vector<py::dict> Ik(const Matrix4& X_Sf) const {
    Pose pose;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c)
        pose.matrix()(r, c) = X_Sf[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
    const kinematics::IkSolutions s = kinematics::SolveIk(model_, pose);
    std::vector<py::dict> out;
    for (int i = 0; i < s.count; ++i) {
      const kinematics::IkSolution& k = s.solutions[static_cast<std::size_t>(i)];
      py::dict d;
      Joints q{};
      for (int j = 0; j < 6; ++j) q[static_cast<std::size_t>(j)] = k.q[j];
      d["q"] = q;
      d["branch"] = kinematics::BranchName(k.branch);
      d["within_limits"] = k.WithinLimits();
      d["near_singular"] = k.NearSingular();
      out.push_back(d);
    }
    return out;
  }

 private:
  static JointVector ToVector(const Joints& q) { return Eigen::Map<const JointVector>(q.data()); }
  kinematics::Puma560Model model_;
};

// The bench's manipulation planner, as `tactus manip rotate | reconfigure`: the seed's ball
// grasp by the given fingers (1-based), a plan, its release checks, and the plan itself.
class Manipulation {
 public:
  Manipulation(const std::string& testbed, const std::string& config,
               std::optional<double> sample_period_s, std::optional<double> squeeze_m)
      : bench_(kinematics::LoadBenchKinematics(testbed.empty() ? Data("config/testbed.yaml")
                                                               : testbed)),
        options_(planning::LoadManipulationConfig(
            config.empty() ? Data("config/manipulation.yaml") : config)) {
    if (sample_period_s) {
      if (!(*sample_period_s > 0.0) || !std::isfinite(*sample_period_s))
        throw py::value_error("sample_period_s must be > 0");
      options_.sample_period_s = *sample_period_s;
      options_.reconfiguration.sample_period_s = *sample_period_s;
    }
    if (squeeze_m) options_.squeeze_m = *squeeze_m;
  }

  // A fixed-point rotation by angle_rad about axis (palm frame) and translation_m of the centre.
  py::dict Rotate(const std::array<double, 3>& axis, double angle_rad,
                  const std::array<double, 3>& translation_m, const std::vector<int>& fingers,
                  const std::string& model) const {
    const Vector3 a(axis[0], axis[1], axis[2]);
    if (!a.allFinite() || a.norm() < 1e-12) throw py::value_error("axis must be finite, nonzero");
    const Vector3 t(translation_m[0], translation_m[1], translation_m[2]);
    if (!std::isfinite(angle_rad) || !t.allFinite())
      throw py::value_error("angle_rad and translation_m must be finite");
    const planning::Grasp grasp = SeedGrasp(fingers, model);
    planning::ManipulationPlan p;
    {
      py::gil_scoped_release release;  // planning takes up to seconds: other threads go on
      p = planning::PlanFixedPoint(bench_, grasp, {a.normalized(), angle_rad, t}, options_);
    }
    return Describe(grasp, p);
  }

  // A reconfiguration: `finger` (1-based) rolls by delta_rad = change of (u_f, v_f, u_o, v_o, psi).
  py::dict Reconfigure(int finger, const std::array<double, 5>& delta_rad,
                       const std::vector<int>& fingers, const std::string& model) const {
    const planning::Grasp grasp = SeedGrasp(fingers, model);
    int index = -1;
    for (std::size_t i = 0; i < grasp.contacts.size(); ++i)
      if (grasp.contacts[i].finger == finger - 1) index = static_cast<int>(i);
    if (index < 0) throw py::value_error("finger " + std::to_string(finger) + " is not in fingers");
    planning::ContactCoords target = grasp.contacts[static_cast<std::size_t>(index)].x;
    for (int i = 0; i < 5; ++i) {
      if (!std::isfinite(delta_rad[static_cast<std::size_t>(i)]))
        throw py::value_error("delta_rad must be finite");
      target[i] += delta_rad[static_cast<std::size_t>(i)];
    }
    planning::ManipulationPlan p;
    {
      py::gil_scoped_release release;
      p = planning::PlanReconfiguration(bench_, grasp, index, target, options_);
    }
    py::dict d = Describe(grasp, p);
    d["finger"] = finger;
    d["target"] = std::vector<double>(p.target.data(), p.target.data() + 5);
    return d;
  }

 private:
  planning::Grasp SeedGrasp(const std::vector<int>& fingers, const std::string& model) const {
    contact::FingerModel m;
    if (!contact::ParseFingerModel(model.c_str(), &m))
      throw py::value_error("model: expected FPC, PCwF, SF or CF, got " + model);
    std::vector<int> idx;
    for (int f : fingers) {
      if (f < 1 || f > kinematics::kNumFingers)
        throw py::value_error("fingers: " + std::to_string(f) + " outside 1..4");
      idx.push_back(f - 1);
    }
    return planning::SeedBallGrasp(idx, options_.ball_radius_m, options_.ball_centre_P_m,
                                   options_.squeeze_m, m);
  }

  static py::dict CheckDict(const planning::PlanCheck& c) {
    py::dict d;
    d["status"] = planning::PlanStatusName(c.status);
    d["sample"] = c.sample;
    d["finger"] = c.finger >= 0 ? c.finger + 1 : -1;
    d["other"] = c.other >= 0 ? c.other + 1 : -1;
    d["value"] = c.value;
    d["detail"] = c.detail;
    return d;
  }

  // The summary of `tactus manip ... --json` (same keys) and the plan: per finger its joints
  // (samples x 6) and expected contacts (samples x 5), and the object's pose per sample.
  py::dict Describe(const planning::Grasp& grasp, const planning::ManipulationPlan& p) const {
    const planning::PlanCheck check = planning::CheckPlan(bench_, grasp, p, options_.checks);
    py::dict d;
    const bool fixed = p.kind == planning::PlanKind::kFixedPoint;
    d["kind"] = fixed ? "fixed_point" : "reconfiguration";
    d["samples"] = p.samples();
    d["sample_period_s"] = p.sample_period_s;
    d["duration_s"] = p.duration_s();
    d["squeeze_m"] = grasp.squeeze_m;
    d["build"] = CheckDict(p.build);
    d["check"] = CheckDict(check);
    d["released"] = check.ok();
    if (fixed) {
      const planning::HeldContactError e = planning::MeasureHeldContacts(bench_, grasp, p);
      py::dict ce;
      ce["centre_m"] = e.centre_m;
      ce["depth_m"] = e.depth_m;
      d["contact_error"] = ce;
    } else {
      d["final_contact_error"] = p.final_contact_error;
      d["interpolation_error_m"] = p.interpolation_error_m;
      py::dict st;
      st["iterations"] = p.steering_iterations;
      st["error"] = p.steering_error;
      st["segments"] = p.segments.size();
      d["steering"] = st;
    }
    py::list fingers;
    for (const planning::FingerTrajectory& tr : p.fingers) {
      py::dict f;
      f["finger"] = tr.finger + 1;
      f["model"] = contact::FingerModelName(tr.model);
      f["moving"] = tr.moving;
      std::vector<std::array<double, 6>> q;
      for (const JointVector& v : tr.q) q.push_back({v[0], v[1], v[2], v[3], v[4], v[5]});
      std::vector<std::array<double, 5>> x;
      for (const planning::ContactCoords& c : tr.contact) x.push_back({c[0], c[1], c[2], c[3], c[4]});
      f["q"] = q;
      f["contact"] = x;
      fingers.append(f);
    }
    d["fingers"] = fingers;
    std::vector<Arm::Matrix4> X;
    for (const Pose& pose : p.X_PO) {
      Arm::Matrix4 m{};
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
          m[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)] = pose.matrix()(r, c);
      X.push_back(m);
    }
    d["X_PO"] = X;
    return d;
  }

  kinematics::BenchKinematics bench_;
  planning::ManipulationOptions options_;
};

// A fuzzy controller file (a path, or a name under config/fuzzy/), evaluated by input name.
class FuzzyController {
 public:
  explicit FuzzyController(const std::string& file)
      : controller_(fuzzy::LoadController(Resolve(file))), ws_(controller_) {}

  std::vector<std::string> inputs() const { return Names(controller_.inputs); }
  std::vector<std::string> outputs() const { return Names(controller_.outputs); }

  // inputs: name -> value (SI, as the file's ranges); returns name -> crisp output (NaN where
  // no rule fired). defuzzifier: "exact" (the exact centroid) or "seed".
  std::map<std::string, double> Evaluate(const std::map<std::string, double>& values,
                                         const std::string& defuzzifier) {
    std::vector<double> x(controller_.inputs.size());
    for (const auto& [name, v] : values) {
      const auto i = controller_.InputIndex(name);
      if (!i) throw py::key_error("no input '" + name + "' in " + controller_.name);
      x[*i] = v;
    }
    if (values.size() != x.size())
      throw py::value_error("give every input of " + controller_.name + ": " +
                            py::str(py::cast(inputs())).cast<std::string>());
    if (defuzzifier != "exact" && defuzzifier != "seed")
      throw py::value_error("defuzzifier is 'exact' or 'seed', got '" + defuzzifier + "'");
    const fuzzy::EvalStatus st =
        fuzzy::Evaluate(controller_, x,
                        defuzzifier == "seed" ? fuzzy::Defuzzifier::kSeed
                                              : fuzzy::Defuzzifier::kExactCentroid,
                        ws_);
    if (st == fuzzy::EvalStatus::kInvalidInput) throw py::value_error("an input is not finite");
    std::map<std::string, double> out;
    for (std::size_t o = 0; o < controller_.outputs.size(); ++o)
      out[controller_.outputs[o].name] = ws_.outputs[o];
    return out;
  }

 private:
  static std::string Resolve(const std::string& file) {
    if (file.find('/') != std::string::npos || file.ends_with(".yaml")) return file;
    return Data("config/fuzzy/" + file + ".yaml");
  }
  template <class Vars>
  static std::vector<std::string> Names(const Vars& vars) {
    std::vector<std::string> n;
    for (const auto& v : vars) n.push_back(v.name);
    return n;
  }
  fuzzy::Controller controller_;
  fuzzy::Workspace ws_;
};

// A scenario file run in lockstep, as `tactus scenario FILE --json`: its summary (JSON text).
std::string RunScenario(const std::string& file, std::optional<std::uint64_t> seed,
                        const std::string& csv, const std::string& lcmlog) {
  app::Scenario sc = app::LoadScenario(file);
  if (seed) sc.seed = *seed;
  app::ScenarioOptions options;
  options.csv_path = csv;
  options.lcmlog_path = lcmlog;
  py::gil_scoped_release release;  // a run takes seconds: other Python threads go on
  return app::RunScenario(sc, options).json;
}

}  // namespace
}  // namespace tactus

PYBIND11_MODULE(tactus_native, m) {
  using namespace tactus;
  m.doc() = "tactus in process: kinematics, fuzzy controllers, manipulation plans, lockstep scenarios";
  py::class_<Arm>(m, "Arm", "One PUMA 560 of the bench, station to fingertip (SI)")
      .def(py::init<const std::string&>(), py::arg("urdf") = "")
      .def("fk", &Arm::Fk, py::arg("q"), "X_Sf, the fingertip pose in the station frame (4x4)")
      .def("jacobian", &Arm::SpatialJacobian, py::arg("q"), "the spatial Jacobian (6x6)")
      .def("ik", &Arm::Ik, py::arg("X_Sf"),
           "every IK solution (up to 8): dicts of q, branch, within_limits, near_singular");
  py::class_<FuzzyController>(m, "FuzzyController", "A fuzzy controller file (config/fuzzy)")
      .def(py::init<const std::string&>(), py::arg("file"))
      .def_property_readonly("inputs", &FuzzyController::inputs)
      .def_property_readonly("outputs", &FuzzyController::outputs)
      .def("evaluate", &FuzzyController::Evaluate, py::arg("inputs"),
           py::arg("defuzzifier") = "exact");
  py::class_<Manipulation>(m, "Manipulation",
                           "The bench's manipulation planner (tactus manip) on the seed's ball grasp")
      .def(py::init<const std::string&, const std::string&, std::optional<double>,
                    std::optional<double>>(),
           py::arg("testbed") = "", py::arg("config") = "", py::arg("sample_period_s") = py::none(),
           py::arg("squeeze_m") = py::none())
      .def("rotate", &Manipulation::Rotate, py::arg("axis"), py::arg("angle_rad"),
           py::arg("translation_m") = std::array<double, 3>{0, 0, 0},
           py::arg("fingers") = std::vector<int>{1, 2, 3, 4}, py::arg("model") = "PCwF",
           "a fixed-point motion, checked")
      .def("reconfigure", &Manipulation::Reconfigure, py::arg("finger"), py::arg("delta_rad"),
           py::arg("fingers") = std::vector<int>{1, 2, 3, 4}, py::arg("model") = "PCwF",
           "a finger's rolling reconfiguration (SUPCI), checked");
  m.def("run_scenario", &RunScenario, py::arg("file"), py::arg("seed") = py::none(),
        py::arg("csv") = "", py::arg("lcmlog") = "",
        "runs a scenario in lockstep; its summary as JSON text (docs/scenarios.md)");
  py::register_exception<tactus::Error>(m, "TactusError", PyExc_RuntimeError);
}
