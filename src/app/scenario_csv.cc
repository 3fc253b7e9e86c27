// The trajectory CSV of a scenario run (docs/scenarios.md "Trajectory CSV").
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <ostream>

#include <Eigen/Geometry>

#include "scenario_run.h"
#include "tactus/core/error.h"

namespace tactus::app {
namespace {

using control::SupervisorState;

// ",%.9g" for each value.
void PutNumbers(std::ostream& out, std::initializer_list<double> values) {
  char buf[64];
  for (const double v : values) {
    std::snprintf(buf, sizeof buf, ",%.9g", v);
    out << buf;
  }
}

void PutPoint(std::ostream& out, const Vector3& p) { PutNumbers(out, {p[0], p[1], p[2]}); }

// Appended after the object pose: per finger the tip-ball centre F in the palm
// and the object frame, then whether it touches the object and the contact
// point in the object frame (nan when not touching). All from the simulator's
// ground truth (ODE's tip geom), not the controller's FK.
void WriteFingertipColumns(std::ostream& out, const sim::GroundTruth& truth) {
  const Pose X_OP = truth.X_PO.inverse();
  for (const auto& f : truth.fingers) PutPoint(out, f.X_PF_ball.translation());
  for (const auto& f : truth.fingers) PutPoint(out, X_OP * f.X_PF_ball.translation());
  for (const auto& f : truth.fingers) {
    out << ',' << (f.touching_object ? 1 : 0);
    if (f.touching_object)
      PutPoint(out, X_OP * f.p_contact_P);
    else
      out << ",nan,nan,nan";
  }
}

// The 24 pad volts, finger by finger, through the bench's analog wiring.
void WritePadColumns(std::ostream& out, const sim::SimBench& bench) {
  std::array<std::array<double, sim::kPadsPerFinger>, sim::kNumArms> pads{};
  const auto& wiring = bench.model().wiring.analog;
  for (int b = 0; b < sim::kNumBoards; ++b)
    for (int ch = 0; ch < sim::kAnalogPerBoard; ++ch) {
      const auto& w = wiring[static_cast<std::size_t>(b)][static_cast<std::size_t>(ch)];
      pads[static_cast<std::size_t>(w.finger)][static_cast<std::size_t>(w.pad)] =
          bench.analog_volts(b, ch);
    }
  for (const auto& finger : pads)
    for (const double v : finger) PutNumbers(out, {v});
}

// One row: time, state, faults, 24 joints, 24 counts, 24 pad volts, object
// pose, fingertips, the active skill and its phase.
void WriteCsvRow(std::ostream& out, double t, const Daemon& d, const sim::SimBench& bench) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6f,%s,%u", t, control::SupervisorStateName(d.state()),
                d.supervisor().faults());
  out << buf;
  for (int f = 0; f < 4; ++f)
    for (int j = 0; j < 6; ++j)
      PutNumbers(out, {d.supervisor().joints()[static_cast<std::size_t>(f)][j]});
  for (int f = 0; f < 4; ++f)
    for (int j = 0; j < 6; ++j)
      out << ','
          << d.supervisor().counts()[static_cast<std::size_t>(f)][static_cast<std::size_t>(j)];
  WritePadColumns(out, bench);
  const Pose& X_PO = bench.truth().X_PO;
  const Eigen::Quaterniond q(X_PO.linear());
  PutNumbers(out, {X_PO.translation().x(), X_PO.translation().y(), X_PO.translation().z(), q.w(),
                   q.x(), q.y(), q.z()});
  WriteFingertipColumns(out, bench.truth());
  const control::Supervisor::Activity a = d.supervisor().activity();
  out << ',' << a.skill << ',' << a.of.phase << '\n';
}

}  // namespace

std::string TrajectoryCsvHeader() {
  std::string h = "time_s,state,faults";
  for (int f = 1; f <= 4; ++f)
    for (int j = 1; j <= 6; ++j) h += ",q" + std::to_string(f) + "_" + std::to_string(j) + "_rad";
  for (int f = 1; f <= 4; ++f)
    for (int j = 1; j <= 6; ++j) h += ",counts" + std::to_string(f) + "_" + std::to_string(j);
  for (int f = 1; f <= 4; ++f)
    for (int k = 1; k <= 6; ++k) h += ",pad" + std::to_string(f) + "_" + std::to_string(k) + "_v";
  h += ",obj_x_m,obj_y_m,obj_z_m,obj_qw,obj_qx,obj_qy,obj_qz";
  // Fingertips (appended: the columns before keep their places).
  for (const char* frame : {"", "o"})
    for (int f = 1; f <= 4; ++f)
      for (const char* axis : {"x", "y", "z"})
        h += ",tip" + std::to_string(f) + "_" + frame + axis + "_m";
  for (int f = 1; f <= 4; ++f) {
    const std::string c = ",contact" + std::to_string(f);
    h += c + c + "_ox_m" + c + "_oy_m" + c + "_oz_m";
  }
  h += ",skill,phase";  // what the supervisor is doing (Supervisor::activity)
  return h;
}

TrajectoryCsv::TrajectoryCsv(const std::string& path, double csv_period_s, double period_s)
    : every_(std::max(1, static_cast<int>(std::lround(csv_period_s / period_s)))) {
  if (path.empty()) return;
  out_.open(path);
  if (!out_) throw Error("cannot write the trajectory CSV '" + path + "'");
  out_ << TrajectoryCsvHeader() << '\n';
  file_ = path;
}

void TrajectoryCsv::Observe(const Daemon& daemon) {
  if (out_.is_open() && daemon.tick() % every_ == 0)
    WriteCsvRow(out_, daemon.time_s(), daemon, daemon.sim()->bench());
}

}  // namespace tactus::app
