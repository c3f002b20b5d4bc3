// The figures of `biped tune thresholds`: for one detection threshold, the false detections and
// the delay against the threshold (model prediction and exact re-detection), and the residuals of
// the fits. Built from numbers the caller has computed (calib/threshold_tuning.h): no log, no fit.
#pragma once

#include <string>
#include <vector>

#include "plot/figure.h"

namespace biped::plot {

/// A threshold curve: one entry per threshold value, every vector as long as `threshold`.
struct ThresholdCurve {
  std::string title;        ///< figure title (ASCII)
  std::string axis_label;   ///< e.g. "horizontal_detect_m"
  std::string axis_unit;    ///< e.g. "mm" (values below are in this unit)
  std::vector<double> threshold;
  std::vector<double> predicted_false_per_1000;  ///< the model's
  std::vector<double> measured_false_per_1000;   ///< re-detection's
  std::vector<double> predicted_mean_delay_ms;   ///< the model's (NaN / inf: none)
  std::vector<double> measured_median_delay_ms;  ///< re-detection's (NaN: no detection)
  std::vector<double> measured_p90_delay_ms;
  double current = 0.0;     ///< the logs' threshold
  double tuned = 0.0;       ///< the chosen one
  double bound_per_1000 = 1.0;
};

/// Two panels over the threshold: false detections per 1000 swings (predicted, measured, the
/// bound as a line), and the delay (predicted mean, measured median and p90); the current and the
/// tuned thresholds marked in both. 1400 x 1000 px. Throws biped::InputError for an empty curve
/// or vectors of different lengths.
Figure threshold_curve_figure(const ThresholdCurve& curve);

/// One residual scatter.
struct ResidualPanel {
  std::string title;
  std::string xlabel, xunit, ylabel, yunit;
  std::vector<double> x, y;  ///< same length
};

/// The panels one under another (1 to 4), 1400 px wide, 420 px per panel, a zero line in each.
/// Throws biped::InputError for no panel, more than 4, or x and y of different lengths.
Figure residual_figure(const std::vector<ResidualPanel>& panels, const std::string& title);

}  // namespace biped::plot
