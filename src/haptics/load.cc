#include "tactus/haptics/load.h"

#include <sstream>

#include "tactus/config/yaml.h"
#include "tactus/core/error.h"

namespace tactus::haptics {
namespace {

using config::Field;

double ReadVoltage(const Field& parent, std::string_view name) {
  auto q = config::FindQuantity(parent, name, {config::kVoltageUnits});
  if (!q)
    parent.Fail("missing voltage '" + std::string(name) + "_v' (or '" + std::string(name) +
                "_mv')");
  return q->field.Number() * q->to_si;
}

double ReadForce(const Field& parent, std::string_view name) {
  auto q = config::FindQuantity(parent, name, {config::kForceUnits});
  if (!q)
    parent.Fail("missing force '" + std::string(name) + "_n' (or '" + std::string(name) + "_lbf')");
  return q->field.Number() * q->to_si;
}

double Positive(const Field& parent, std::string_view name, double value) {
  if (!(value > 0.0)) parent.Fail("'" + std::string(name) + "' must be positive");
  return value;
}

Calibration ReadCalibration(const Field& f) {
  Calibration c;
  const std::string model = f["model"].OneOf({"power", "linear", "divider"});
  if (model == "power") {
    c.model = Calibration::Model::kPower;
    c.sensitivity_v = Positive(f, "sensitivity", ReadVoltage(f, "sensitivity"));
    c.exponent = Positive(f, "exponent", f["exponent"].Number());
  } else if (model == "linear") {
    c.model = Calibration::Model::kLinear;
    c.gain_v_per_n = Positive(f, "gain_v_per_n", f["gain_v_per_n"].Number());
  } else {
    c.model = Calibration::Model::kDivider;
    c.supply_v = Positive(f, "supply", ReadVoltage(f, "supply"));
    c.half_force_n = Positive(f, "half_force", ReadForce(f, "half_force"));
  }
  // Saturation: an amplifier rail in volts, or the pad's rated force.
  const bool by_volts = config::FindQuantity(f, "saturation", {config::kVoltageUnits}).has_value();
  const bool by_force = config::FindQuantity(f, "rated_force", {config::kForceUnits}).has_value();
  if (by_volts == by_force)
    f.Fail("give exactly one of 'saturation_v' or 'rated_force_n' (or _lbf)");
  c.saturation_v =
      by_volts ? Positive(f, "saturation", ReadVoltage(f, "saturation"))
               : c.VoltsFromNewtons(Positive(f, "rated_force", ReadForce(f, "rated_force")));
  if (c.model == Calibration::Model::kDivider && !(c.saturation_v < c.supply_v))
    f.Fail("a divider cannot reach its supply: saturation must lie below supply_v");
  return c;
}

HapticsConfig Read(const Field& root) {
  HapticsConfig h;
  const Field adc = root["adc"];
  h.adc.full_scale_v = Positive(adc, "full_scale", ReadVoltage(adc, "full_scale"));
  h.adc.bits = static_cast<int>(adc["bits"].Integer());
  if (h.adc.bits < 2 || h.adc.bits > 24) adc["bits"].Fail("bits must be in [2, 24]");

  FingertipSensorConfig base;
  base.adc_full_scale_v = h.adc.full_scale_v;
  base.calibration = ReadCalibration(root["calibration"]);
  const double v_sat = base.calibration.SaturationVolts();
  if (!(v_sat < 0.999 * h.adc.full_scale_v)) {
    std::ostringstream msg;
    msg << "the pads saturate at " << v_sat << " V, which the converter (full scale "
        << h.adc.full_scale_v << " V) reads as a rail fault";
    root["calibration"].Fail(msg.str());
  }
  base.fault_below_v = Positive(root, "fault_below", ReadVoltage(root, "fault_below"));

  base.pad_radius_m = Positive(root, "pad_radius", config::ReadLength(root, "pad_radius"));
  if (const auto law = root.Find("tip_squeeze")) {
    base.squeeze_at_reference_m =
        Positive(*law, "at_reference", config::ReadLength(*law, "at_reference"));
    base.squeeze_reference_force_n =
        Positive(*law, "reference_force", ReadForce(*law, "reference_force"));
  }
  const Field pads = root["pads"];
  if (!pads.IsSequence() || pads.Size() != kPadsPerFingertip)
    pads.Fail("expected " + std::to_string(kPadsPerFingertip) + " pads (pad 1 first)");
  for (std::size_t i = 0; i < kPadsPerFingertip; ++i) {
    const Field p = pads.At(i);
    PadConfig& pad = base.pads[i];
    pad.u_m = config::ReadLength(p, "u");
    pad.v_m = config::ReadLength(p, "v");
    pad.top_row = p["top_row"].Bool();
    pad.threshold_v = Positive(p, "threshold", ReadVoltage(p, "threshold"));
    if (!(pad.threshold_v < v_sat)) p.Fail("threshold must lie below the saturation voltage");
  }

  const Field fingers = root["fingers"];
  if (!fingers.IsSequence() || fingers.Size() == 0)
    fingers.Fail("expected a list with one entry per finger");
  for (std::size_t k = 0; k < fingers.Size(); ++k) {
    const Field f = fingers.At(k);
    FingertipSensorConfig sensor = base;
    if (auto dead = f.Find("dead_pads")) {
      if (!dead->IsSequence()) dead->Fail("expected a list of pad numbers 1..6");
      for (std::size_t j = 0; j < dead->Size(); ++j) {
        const long long n = dead->At(j).Integer();
        if (n < 1 || n > static_cast<long long>(kPadsPerFingertip))
          dead->At(j).Fail("pad number " + std::to_string(n) + " is not in 1..6");
        sensor.pads[static_cast<std::size_t>(n - 1)].dead = true;
      }
    }
    if (auto thr = f.Find("thresholds_v")) {
      const auto t = thr->Numbers<6>();
      for (std::size_t j = 0; j < kPadsPerFingertip; ++j) {
        if (!(t[j] > 0.0 && t[j] < v_sat))
          thr->At(j).Fail("threshold must be positive and below saturation");
        sensor.pads[j].threshold_v = t[j];
      }
    }
    h.fingers.push_back(sensor);
  }

  const Field s = root["slip_check"];
  h.slip_check.tolerance_m = Positive(s, "tolerance", config::ReadLength(s, "tolerance"));
  h.slip_check.max_iterations = static_cast<int>(s["max_iterations"].Integer());
  if (h.slip_check.max_iterations < 1) s["max_iterations"].Fail("must be at least 1");
  h.slip_check.force_input = s["force_input"].String();
  h.slip_check.position_input = s["position_input"].String();
  h.slip_check.output = s["output"].String();
  h.slip_check.defuzzifier = s["defuzzifier"].OneOf({"exact", "seed"}) == "seed"
                                 ? fuzzy::Defuzzifier::kSeed
                                 : fuzzy::Defuzzifier::kExactCentroid;
  return h;
}

}  // namespace

HapticsConfig LoadHapticsConfig(const std::string& file) { return Read(Field::LoadFile(file)); }

HapticsConfig ParseHapticsConfig(const std::string& text, const std::string& name) {
  return Read(Field::LoadString(text, name));
}

}  // namespace tactus::haptics
