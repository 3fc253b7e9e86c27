#pragma once
/// @file
/// Where on the fingertip a flat face touches it, from the six pad forces by
/// the pads' contact model rather than their centroid (docs/haptics.md
/// "Contact direction from the pad forces").
///
/// The centroid (sensor.h) lies in the convex hull of the loaded pad centres
/// and is pulled towards the middle of the array: with a contact cap wider
/// than the array (2 mm of squeeze on the 1.375 in tip makes a cap 24 mm
/// across; the pad centres span 9.5 × 19 mm) it moves about half as far as
/// the contact does, by an amount that changes with the squeeze. The fit
/// inverts the model instead. Against a plane, the undeformed tip sphere's
/// interference at the unit direction d (in F) is δ(d) = h − r_f (1 − n·d)
/// where the face touches at n with depth h; a Winkler layer carries
/// pressure ∝ δ, so pad k carries
///   F_k = Σ_s w · max(0, A + b·d_s)      (samples s of pad k's disc)
/// with b = c r_f n and A = c (h − r_f), c the unknown stiffness scale. On the
/// samples in contact this is linear in (A, b): four unknowns, six pads. The
/// active set (samples with A + b·d_s > 0) is found by iterating the least
/// squares. n = b/|b| and h = (A + |b|)/c. The direction along the array's
/// long axis (v) comes from the slope across the three columns, the scale c
/// from the curvature (middle column against the corners), so a contact
/// seen by two columns alone does not give the scale: there, if the tip's
/// squeeze law is configured, the fit takes the scale from it instead
/// (h = h_ref (F/F_ref)^(2/3), the total F carried as the cap's pressure)
/// and solves for n and h alone (Levenberg–Marquardt); otherwise it says so.
#include <array>

#include "tactus/core/types.h"
#include "tactus/haptics/sensor.h"

namespace tactus::haptics {

struct FlatContactFit {
  bool ok = false;
  /// Unit direction from the finger centre F to the contact, in F.
  Vector3 n_F = Vector3::UnitX();
  /// The model's interference at n (the squeeze of the tip's surface), m.
  double depth_m = 0.0;
  /// RMS of (measured − modelled) over the pads used, N.
  double rms_residual_n = 0.0;
  /// Pads that carried a modelled or measured load.
  int pads_used = 0;
  int iterations = 0;
  /// The scale came from the tip's squeeze law (two pad columns loaded),
  /// not from the pads (FingertipSensorConfig::squeeze_at_reference_m).
  bool by_squeeze_law = false;
  /// When !ok: why ("fewer than four live pads", ...). Static storage.
  const char* why = "";
};

/// Fits the contact of a flat face from one read (ReadFingertip's forces;
/// unloaded live pads count as carrying nothing, dead and faulted pads are
/// left out). `tip_radius_m` is the fingertip's radius. Allocation-free.
FlatContactFit FitFlatContact(const FingertipSensorConfig& sensor, const FingertipReading& reading,
                              double tip_radius_m);

}  // namespace tactus::haptics
