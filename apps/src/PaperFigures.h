#pragma once
// The paper's Figs. 7-11 as gnuplot scripts over the written files of a paper sweep folder,
// drawn to PNG and SVG (a reader can restyle and redraw them with `gnuplot FIG.gp`).

#include <string>
#include <vector>

namespace handexo::cli {

/// Writes DIR/figures/fig7..fig11.{gp,png,svg} from DIR/cases/*/timeseries.csv and
/// DIR/paper_summary.csv. Returns the problems (gnuplot missing or failing); empty when all drew.
std::vector<std::string> drawPaperFigures(const std::string& dir);

}  // namespace handexo::cli
