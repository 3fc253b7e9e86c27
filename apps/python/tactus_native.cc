// tactus_native: in-process bindings (pybind11) of the computations a user reaches for
// without a daemon: the PUMA's forward and inverse kinematics and Jacobian, a fuzzy
// controller, and a lockstep scenario with its summary. Glue only: each function calls the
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
#include "tactus/config/data_path.h"
#include "tactus/core/error.h"
#include "tactus/fuzzy/engine.h"
#include "tactus/fuzzy/load.h"
#include "tactus/kinematics/forward_kinematics.h"
#include "tactus/kinematics/inverse_kinematics.h"
#include "tactus/kinematics/puma560_model.h"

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
  m.doc() = "tactus in process: kinematics, fuzzy controllers, lockstep scenarios";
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
  m.def("run_scenario", &RunScenario, py::arg("file"), py::arg("seed") = py::none(),
        py::arg("csv") = "", py::arg("lcmlog") = "",
        "runs a scenario in lockstep; its summary as JSON text (docs/scenarios.md)");
  py::register_exception<tactus::Error>(m, "TactusError", PyExc_RuntimeError);
}
