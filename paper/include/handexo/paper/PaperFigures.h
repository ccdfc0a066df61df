#pragma once
// The paper's Figs. 7-11 as gnuplot scripts over the written files of a paper sweep folder,
// drawn to PNG and SVG (a reader can restyle and redraw them with `gnuplot FIG.gp`).

#include <string>
#include <utility>
#include <vector>

namespace handexo {

/// Writes DIR/figures/fig7..fig11.{gp,png,svg} from DIR/cases/*/timeseries.csv and
/// DIR/paper_summary.csv. With `pastStop`, a sweep folder inside DIR holding the same cases run on
/// past the motion's end (DIR/PAST_STOP/cases/*), Figs. 8 and 9 draw those runs with the phases
/// of the motion shaded (closing, opening, after the stop: MotionPhases.h, from its passive
/// case). Returns the problems (gnuplot missing or failing); empty when all drew.
std::vector<std::string> drawPaperFigures(const std::string& dir, const std::string& pastStop = "");

/// Writes DIR/stability_map.{gp,png,svg}: the map `MAP`_map.csv of peak ring force over log kp x
/// log m, its oscillating cells marked, and the boundary of each of `boundaries` (NAME_boundary.csv
/// files in DIR, with their legend titles). Returns the problems, as drawPaperFigures.
std::vector<std::string> drawStabilityMap(
    const std::string& dir, const std::string& map,
    const std::vector<std::pair<std::string, std::string>>& boundaries);

}  // namespace handexo
