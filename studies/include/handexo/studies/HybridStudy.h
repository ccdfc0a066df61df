#pragma once
/// \file
/// The hybrid inverse/forward dynamics study of the paper (section 2.3).
///
/// \par What one run does
/// The finger coordinates with a PrescribedCoordinate follow their trajectories (Simbody Motion,
/// position level); everything else (the exoskeleton's gear train, the thumb) is integrated
/// forward, driven by the motor torque and the ring forces. At every reported frame the run
/// realizes the state to Acceleration, reads the torques the prescribed coordinates need
/// (`findMotionForces`), computes each muscle's moment arms and maximum attainable force at that
/// state, solves the load sharing problem (paper eq. 3) and records a row.
///
/// \par Muscles that pull on free bodies
/// A muscle that spans a forward-dynamics coordinate (the FDI ulnar head spans the thumb's CMC)
/// applies its latest solved force to the system: after each frame its tension in the State ramps
/// linearly from its present value to the solved a * fmax over the next report interval (a
/// first-order hold, one frame late). The tension is thus continuous in time and the integrator
/// never restarts, which keeps an implicit integrator's step size and order. The torques that
/// tension already exerts on the prescribed coordinates are added back to the ID torques before
/// load sharing, so the muscles balance the whole demand and the held force is not counted twice.

#include <functional>
#include <memory>
#include <nlohmann/json.hpp>

#include "handexo/base/Table.h"

namespace SimTK {
class State;
}

namespace handexo {

class Model;
class ModelSpec;

/// A finished run: the table (one row per frame), its summary, and the state of every frame
/// (StateRecorder.h: time, q and u of the independent coordinates; what the viewer replays).
struct StudyRun {
    Table table;
    nlohmann::json summary;
    Table states;
};

class HybridStudy {
public:
    /// Finds the study's parts in `model` (a Study element, at least one PrescribedCoordinate, the
    /// motor, load cell and controller, the muscles, LoadSharing). Throws InputError naming what
    /// is missing.
    explicit HybridStudy(const Model& model);
    /// The same, with the Study and LoadSharing settings taken from `settings` (an edited copy of
    /// model.spec(), say): they are not part of the Simbody system, so a sweep varies them per
    /// run on one built model. `settings` is copied; it need not outlive the study.
    HybridStudy(const Model& model, const ModelSpec& settings);
    ~HybridStudy();

    /// Runs from `initial` (a state of the model, e.g. model.initialState() with parameters set).
    /// `progress` is called with the fraction done, at most every few milliseconds of work.
    StudyRun run(const SimTK::State& initial,
                 const std::function<void(double)>& progress = {}) const;

private:
    struct Parts;
    std::unique_ptr<Parts> m_parts;
};

}  // namespace handexo
