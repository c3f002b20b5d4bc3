// A demo figure from synthetic walking-like data: every feature of the plotting layer on one
// page (series, bands, spans, events, thresholds, legend, equal aspect, footprints on tiles
// coloured by height with a colour bar). Used by the tests and to eyeball the look.
#pragma once

#include "plot/figure.h"

namespace biped::plot {

/// Builds the demo figure (2 x 2 subplots). `phase_rad` shifts the synthetic signals, so two
/// different phases give two different images.
Figure demo_figure(double phase_rad = 0.0, const FigureOptions& options = {});

}  // namespace biped::plot
