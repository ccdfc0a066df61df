#pragma once
// Made-up paper cases whose verdicts are known: the paper's own story, every statement true.

#include <string>
#include <vector>

#include "handexo/paper/PaperReport.h"

namespace handexo::test {

inline PaperCase admittance(double m, double kp, double peak, bool oscillating = false) {
    PaperCase c;
    c.id = "m" + std::to_string(m) + "_kp" + std::to_string(kp);
    c.mode = "admittance";
    c.m = m;
    c.c = 0.01;
    c.kp = kp;
    c.kd = 0;
    c.closingMeanTorque = m >= 10 ? -0.05 : 0.04;
    c.summary = {{"peak_ring_force_z", peak},
                 {"peak_ring_force_z_closing", peak},
                 {"oscillating", oscillating},
                 {"oscillation_index", oscillating ? 0.4 : 0.05},
                 {"mean_activation_flexors", m >= 10 ? 0.06 : 0.04},
                 {"mean_activation_extensors", m >= 10 ? 0.09 : 0.07}};
    return c;
}

inline std::vector<PaperCase> paperLike() {
    PaperCase passive;
    passive.id = "passive";
    passive.mode = "passive";
    passive.closingMeanTorque = 0;
    passive.summary = {{"peak_ring_force_z", 1.449},      {"peak_ring_force_z_closing", 1.449},
                       {"peak_motor_angle_deg", 13.8},    {"oscillating", false},
                       {"mean_activation_flexors", 0.05}, {"mean_activation_extensors", 0.08}};
    return {passive,
            admittance(0.1, 0.1, 1.2),
            admittance(0.1, 1, 0.8),
            admittance(0.1, 2, 0.7, true),
            admittance(0.01, 0.1, 1.1),
            admittance(0.01, 0.5, 0.7),
            admittance(0.01, 1, 0.52),
            admittance(0.01, 1.5, 0.6, true),
            admittance(1, 1, 1.3),
            admittance(10, 1, 2.5)};
}

}  // namespace handexo::test
