#pragma once
/// \file
/// A finished run put back frame by frame for drawing: the model rebuilt from the run folder's
/// `model.xml`, each frame's time, q and u from `states.csv` set into a State (no integration),
/// and at each frame every body's pose, every muscle's path points and every ring's force, all
/// in ground; the muscles' activations and forces come from `timeseries.csv`.
///
/// \par Frames
/// G, ground. A body pose is X_GB: the position of B's origin in G (m) and the rotation R_GB as a
/// unit quaternion (x, y, z, w).

#include <memory>
#include <string>
#include <vector>

#include "handexo/base/Table.h"

namespace handexo {

class Model;
class Registry;

/// What is drawn of a model, in the order the frames list it.
struct ViewerModelInfo {
    std::vector<std::string> bodies;  ///< every Body component, followers included
    struct Muscle {
        std::string name;
        int points = 0;                ///< points drawn of its path in every frame (src/DrawnPath.h)
        std::string group;             ///< "flexor", "extensor" or "" (moment arm sign)
        double maxIsometricForce = 0;  ///< F0, N
    };
    std::vector<Muscle> muscles;
    struct Ring {
        std::string name, ringBody, fingerBody;
    };
    std::vector<Ring> rings;
};

/// One run (or one model at rest), frame by frame.
struct ViewerRun {
    std::string label;         ///< what the page calls it
    std::string source;        ///< the run folder or model file it came from
    std::vector<double> time;  ///< s, one a frame
    /// frames x bodies x 7: p_GB (m) then R_GB as (x, y, z, w)
    std::vector<double> bodyPoses;
    /// frames x (all muscles' points, in muscle order) x 3: drawn path points in G, m
    std::vector<double> musclePoints;
    /// frames x rings x 3: the ring centre in G (m), and the force of the finger on the ring in
    /// G (N), from the ring bushing at the replayed state
    std::vector<double> ringCentres, ringForces;
    /// per muscle, one value a frame (empty without timeseries.csv): activation, force (N) and
    /// force / F0
    std::vector<std::vector<double>> activation, force, normalizedForce;
    /// from timeseries.csv (empty without it): the driven coordinate's angle and the motor
    /// angle in degrees, the load cell's z force in N
    std::string drivenCoordinate;
    std::vector<double> drivenAngleDeg, motorAngleDeg, ringForceZ;
};

/// A run folder or a model file, read and rebuilt.
class RunSource {
public:
    /// `path`: a run folder (model.xml, states.csv, timeseries.csv as `handexo run` writes them)
    /// or a model file (.xml: drawn at its initial state, one frame). Throws InputError saying
    /// which file is missing or wrong.
    RunSource(const std::string& path, const Registry& registry);
    ~RunSource();

    const Model& model() const { return *m_model; }
    const std::string& path() const { return m_path; }
    bool isRun() const { return m_states.rowCount() > 0; }
    const Table& states() const { return m_states; }
    const Table& timeseries() const { return m_timeseries; }

private:
    std::string m_path;
    std::unique_ptr<Model> m_model;
    Table m_states, m_timeseries;
};

/// What `model` draws.
ViewerModelInfo calcViewerModelInfo(const Model& model, const Table& timeseries);

/// Replays every frame of `source`, labelled `label`. Throws InputError when states.csv and
/// timeseries.csv disagree on the frames.
ViewerRun replayRun(const RunSource& source, const ViewerModelInfo& info, const std::string& label);

}  // namespace handexo
