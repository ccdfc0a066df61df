#pragma once
/// \file
/// The paper's pictures of the model, drawn by the viewer through headless Chromium from the case
/// folders of a paper sweep (which must hold states.csv and model.xml: `handexo paper` writes
/// them):
/// - figures/fig2b.png: the assembled hand and exoskeleton at rest (paper Fig. 2b), the passive
///   case's first frame;
/// - figures/fig12.png: snapshots while the finger closes and while it opens (the instants of
///   fastest flexion and extension), the passive mode beside the best assistive case, muscles
///   coloured by activation (OpenSim's classic map), one colour bar (paper Fig. 12).

#include <string>
#include <vector>

#include "handexo/paper/PaperReport.h"

namespace handexo {

class Registry;

/// Draws figures/fig2b.png and figures/fig12.png into paper sweep folder `dir`. Returns the
/// problems (Chromium or the viewer page missing, a case without states); empty when both drew.
std::vector<std::string> drawPaperSnapshots(const std::string& dir,
                                            const std::vector<PaperCase>& cases,
                                            const Registry& registry);

}  // namespace handexo
