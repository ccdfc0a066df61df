// The translation as a whole, against independent numbers: OpenSim 4.4.1's arm26 moment arms
// and lengths (../shared/reference/opensim, skipped where absent), the shipped hand model that
// was transcribed by hand from Lee et al.'s .osim, and one model in four format versions.

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "GaitLengthsCheck.h"
#include "ImportTestSupport.h"
#include "handexo/base/Table.h"
#include "handexo/base/XmlModel.h"
#include "handexo/core/CoordinateCouplerConstraint.h"
#include "handexo/core/FunctionSpec.h"
#include "handexo/muscles/HillMuscleSpec.h"
#include "opensim/OsimFixtures.h"

namespace handexo::test {
namespace {

struct PathAt {
    double length = 0;
    bool wraps = false;  ///< some wrap touches the path
    std::map<std::string, double> momentArms;
};

// the muscle's path at `state` (Position)
PathAt pathOf(const Model& model, const SimTK::State& state, const std::string& muscle) {
    const auto* m = model.findComponentAs<Muscle>(muscle);
    EXPECT_TRUE(m) << muscle;
    if (!m) return {};
    const MusclePath path = m->bindPath(model);
    PathGeometry g;
    path.calcGeometry(state, g, false);
    PathAt out;
    out.length = g.length;
    for (const PathPointTag& t : g.tags)
        out.wraps = out.wraps || t.kind != WrappedPointKind::PathPoint;
    for (std::size_t i = 0; i < path.getCoordinateNames().size(); ++i)
        out.momentArms[path.getCoordinateNames()[i]] = g.momentArms[i];
    return out;
}

std::vector<std::map<std::string, std::string>> readCsv(const std::string& file) {
    std::ifstream in(file);
    std::string line;
    std::getline(in, line);
    std::vector<std::string> header;
    std::stringstream h(line);
    for (std::string f; std::getline(h, f, ',');) header.push_back(f);
    std::vector<std::map<std::string, std::string>> rows;
    while (std::getline(in, line)) {
        std::stringstream l(line);
        std::map<std::string, std::string> row;
        std::size_t k = 0;
        for (std::string f; std::getline(l, f, ',') && k < header.size(); ++k) row[header[k]] = f;
        rows.push_back(row);
    }
    return rows;
}

const char* kArm26 = "arm26/arm26_v40000_myoconverter.osim";
const char* kMomentArms = "arm26/opensim441-myoconverter/arm26_moment_arms_opensim441.csv";
const char* kLengths = "arm26/opensim441-myoconverter/arm26_mtu_length_tendon_force_opensim441.csv";

std::unique_ptr<Model> importArm26(const std::string& file) {
    return buildImported(importOsimFile(referenceFile(file).string()));
}

void setArm(const Model& model, SimTK::State& s, double shoulder, double elbow) {
    setQ(model, s, "r_shoulder_elev", shoulder);
    setQ(model, s, "r_elbow_flex", elbow);
    model.system().realize(s, SimTK::Stage::Position);
}

// The largest difference from OpenSim's number per muscle, and where.
struct Worst {
    double error = 0;
    std::string where;
    void add(double e, const std::string& at) {
        if (e > error) error = e, where = at;
    }
};

// Muscles whose wrapped paths handexo computes otherwise than OpenSim 4.4.1, for reasons in
// OpenSim (docs/wrapping-notes.md, "Measured against OpenSim 4.4.1"): BRA over one cylinder
// (0.21 mm in moment arm near full extension: with one wrap OpenSim keeps its rough tangent
// points), TRIlong over two cylinders and an ellipsoid (3.3 mm in moment arm, 4.3 mm in length:
// from its second pass OpenSim measures the straight parts to the first pass's tangent points, a
// stale cache). handexo keeps the consistent path; switching both behaviours on in an experiment
// reproduced OpenSim's numbers to 6e-7 m. Their straight-line poses agree (BRA to 1e-17 m); each
// is printed, and the other muscles are checked to 1e-4 m.
const std::set<std::string> kWrappingPending = {"TRIlong", "BRA"};

void expectWithinTenthOfMillimetre(const std::map<std::string, Worst>& worst,
                                   const std::string& what) {
    for (const auto& [muscle, w] : worst) {
        std::cout << "arm26 " << what << " of " << muscle << ": largest difference from OpenSim "
                  << "4.4.1 " << w.error << " m (" << w.where << ")"
                  << (kWrappingPending.count(muscle) ? " [differs from OpenSim: docs/wrapping-notes.md]" : "") << "\n";
        if (!kWrappingPending.count(muscle)) {
            EXPECT_LT(w.error, 1e-4) << muscle << " " << w.where;
        }
    }
}

TEST(ImportOsim, Arm26GivesOpenSim441sMomentArms) {
    HANDEXO_REQUIRE_REFERENCE(kArm26);
    HANDEXO_REQUIRE_REFERENCE(kMomentArms);
    auto model = importArm26(kArm26);
    SimTK::State s = model->initialState();
    std::map<std::string, Worst> worst;
    Worst straight;  // every pose where no wrap touches the path
    const auto rows = readCsv(referenceFile(kMomentArms).string());
    ASSERT_EQ(rows.size(), 225u);
    for (const auto& row : rows) {
        setArm(*model, s, std::stod(row.at("r_shoulder_elev_rad")),
               std::stod(row.at("r_elbow_flex_rad")));
        PathAt p = pathOf(*model, s, row.at("muscle"));
        const double error =
            std::abs(p.momentArms[row.at("swept_coordinate")] - std::stod(row.at("moment_arm_m")));
        const std::string at = "about " + row.at("swept_coordinate") + " at " +
                               row.at("r_shoulder_elev_rad") + ", " + row.at("r_elbow_flex_rad");
        worst[row.at("muscle")].add(error, at);
        if (!p.wraps && !kWrappingPending.count(row.at("muscle")))
            straight.add(error, row.at("muscle") + " " + at);
    }
    expectWithinTenthOfMillimetre(worst, "moment arms");
    std::cout << "arm26 moment arms where no wrap touches: largest difference " << straight.error
              << " m (" << straight.where << ")\n";
    // the reference folder's suggested tolerance for lengths (its README, 2.2): OpenSim's straight
    // paths differ from ours by 1.7e-7 m at most (BICshort, which never wraps)
    EXPECT_LT(straight.error, 1e-6) << straight.where;
}

TEST(ImportOsim, Arm26GivesOpenSim441sLengths) {
    HANDEXO_REQUIRE_REFERENCE(kArm26);
    HANDEXO_REQUIRE_REFERENCE(kLengths);
    auto model = importArm26(kArm26);
    SimTK::State s = model->initialState();
    std::map<std::string, Worst> worst;
    const auto rows = readCsv(referenceFile(kLengths).string());
    ASSERT_EQ(rows.size(), 90u);
    for (const auto& row : rows) {
        setArm(*model, s, std::stod(row.at("r_shoulder_elev_rad")),
               std::stod(row.at("r_elbow_flex_rad")));
        const double error = std::abs(pathOf(*model, s, row.at("muscle")).length -
                                      std::stod(row.at("mtu_length_m")));
        worst[row.at("muscle")].add(
            error, "at " + row.at("r_shoulder_elev_rad") + ", " + row.at("r_elbow_flex_rad"));
    }
    expectWithinTenthOfMillimetre(worst, "lengths");
}

TEST(ImportOsim, Arm26InEveryVersionGivesTheSameLengthsAndMomentArms) {
    const std::vector<std::string> files = {
        "arm26/arm26_v10901_core-ID.osim",      "arm26/arm26_v10902_core-JNI_arm26_20.osim",
        "arm26/arm26_v20302_core-CMC.osim",     "arm26/arm26_v20303_core-Tests-shared.osim",
        "arm26/arm26_v30000_core-Analyze.osim", "arm26/arm26_v40000_opensim-models.osim",
        "arm26/arm26_v40000_myoconverter.osim"};
    for (const auto& f : files) HANDEXO_REQUIRE_REFERENCE(f);
    const std::vector<std::string> muscles = {"TRIlong", "TRIlat",   "TRImed",
                                              "BIClong", "BICshort", "BRA"};
    auto reference = importArm26(files.back());
    SimTK::State sr = reference->initialState();
    for (const auto& f : files) {
        auto model = importArm26(f);
        SimTK::State s = model->initialState();
        double worst = 0;
        for (double shoulder : {-1.0, 0.0, 0.8, 2.0})
            for (double elbow : {0.0, 0.7, 1.5, 2.2}) {
                setArm(*model, s, shoulder, elbow);
                setArm(*reference, sr, shoulder, elbow);
                for (const auto& m : muscles) {
                    PathAt a = pathOf(*model, s, m), b = pathOf(*reference, sr, m);
                    worst = std::max(worst, std::abs(a.length - b.length));
                    for (const char* q : {"r_shoulder_elev", "r_elbow_flex"})
                        worst = std::max(worst, std::abs(a.momentArms[q] - b.momentArms[q]));
                }
            }
        // the 10901-20302 files write the wrap rotations to 8 decimals, the others to 6 digits
        EXPECT_LT(worst, 1e-6) << f;
    }
}

TEST(ImportOsim, EveryReferenceModelImportsAndBuilds) {
    // every .osim of the reference folder, 10901 to 40000, with nothing left out but the gait
    // model's CoordinateActuators (reserve and lumbar torques)
    const std::map<std::string, std::size_t> files = {
        {"arm26/arm26_v10901_core-ID.osim", 0},
        {"arm26/arm26_v10902_core-JNI_arm26_20.osim", 0},
        {"arm26/arm26_v20302_core-CMC.osim", 0},
        {"arm26/arm26_v20303_core-Tests-shared.osim", 0},
        {"arm26/arm26_v30000_core-Analyze.osim", 0},
        {"arm26/arm26_v40000_opensim-models.osim", 0},
        {"arm26/arm26_v40000_myoconverter.osim", 0},
        {"lee2015/2nd_Hand_Model_Mass.osim", 0},
        {"muscle-lengths/subject_walk_armless_18musc_v30000.osim", 15},
        {"muscle-lengths/walk_gait1018_subject01_v30000.osim", 0},
        {"wrist-hand/wrist_v10905_core-JNI.osim", 0},
        {"wrapping/WrapPathCustomJointMomentArmTest_v20001.osim", 0},
        {"wrapping/test_wrapAllVis_v30000.osim", 0},
        {"wrapping/testWrapObject_updateFromXMLNode30515_v20302.osim", 0}};
    for (const auto& [file, leftOut] : files) {
        HANDEXO_REQUIRE_REFERENCE(file);
        const ImportedModel m = importOsimFile(referenceFile(file).string());
        EXPECT_EQ(countNotes(m, TranslationNoteKind::LeftOut), leftOut) << file;
        for (const TranslationNote& n : notesOf(m.notes, TranslationNoteKind::LeftOut))
            EXPECT_EQ(n.element, "CoordinateActuator") << n.str();
        EXPECT_NO_THROW(buildImported(m)) << file;
    }
}

TEST(ImportOsim, TheSmallModelInFourVersionsImportsToOneHandexoModel) {
    const std::string reference =
        writeModelXml(importText(kSmallModel40600).spec, importRegistry());
    for (const char* text : {kSmallModel10902, kSmallModel20302, kSmallModel30000})
        EXPECT_EQ(writeModelXml(importText(text).spec, importRegistry()), reference);
    EXPECT_NO_THROW(buildImported(importText(kSmallModel40600)));
}

// ---- two gait models over their motions against OpenSim 4.4.1's stored lengths ------------

// each coupled coordinate at its coupler's value (as OpenSim's assembly leaves it)
void satisfyCouplers(const Model& model, SimTK::State& s) {
    for (int pass = 0; pass < 4; ++pass)
        for (const auto* c : model.componentsOf<CoordinateCouplerConstraint>()) {
            const auto& spec = c->spec();
            const double x = s.getQ()[model.built().qIndex(s, spec.independent_coordinate)];
            setQ(model, s, spec.dependent_coordinate,
                 spec.scale_factor * makeFunction(spec.functions.at(0))->calcValue(x));
        }
}

// the largest difference per muscle from the stored lengths over the motion, relative to
// OpenSim's test tolerance 18e-6 max(|a|, |b|, 1)
std::map<std::string, Worst> gaitLengths(const std::string& osim, const std::string& motion,
                                         const std::string& lengths) {
    const OsimModel read = readOsim(referenceFile(osim).string());
    auto model = buildImported(importOsim(read));
    const OsimTable q = readOsimTable(referenceFile(motion).string());
    const OsimTable l = readOsimTable(referenceFile(lengths).string());
    EXPECT_EQ(q.rows.size(), l.rows.size());
    std::map<std::string, Worst> worst;
    SimTK::State s = model->initialState();
    for (std::size_t r = 0; r < std::min(q.rows.size(), l.rows.size()); ++r) {
        s.updQ() = model->initialState().getQ();
        for (std::size_t k = 1; k < q.labels.size(); ++k) {
            const std::string name = coordinateOfColumn(q.labels[k]);
            const OsimCoordinate* c = read.findCoordinate(name);
            // the _beta columns hold radians under inDegrees=yes; the couplers set them
            if (!c || name.find("_beta") != std::string::npos) continue;
            const bool degrees = c->motion_type == OsimMotionType::Rotational;
            setQ(*model, s, name, q.rows[r][k] * (degrees ? M_PI / 180 : 1.0));
        }
        satisfyCouplers(*model, s);
        model->system().realize(s, SimTK::Stage::Position);
        for (std::size_t k = 1; k < l.labels.size(); ++k) {
            const std::string muscle = muscleOfColumn(l.labels[k]);
            const double ours = pathOf(*model, s, muscle).length, theirs = l.rows[r][k];
            worst[muscle].add(std::abs(ours - theirs) /
                                  (18e-6 * std::max({std::abs(ours), std::abs(theirs), 1.0})),
                              "at t = " + formatNumber(l.rows[r][0]) + " s");
        }
    }
    return worst;
}

const char* kGait1018 = "muscle-lengths/walk_gait1018_subject01_v30000.osim";
const char* kGait1018Motion = "muscle-lengths/walk_gait1018_state_reference.mot";
const char* kGait1018Lengths =
    "muscle-lengths/std_testGeometryPathWrapping_walk_gait1018_muscle_lengths.sto";

TEST(ImportOsim, Gait1018GivesOpenSimsMuscleLengthsOverItsMotion) {
    // conditional and moving path points, spline-driven knee, no wraps
    for (const char* f : {kGait1018, kGait1018Motion, kGait1018Lengths})
        HANDEXO_REQUIRE_REFERENCE(f);
    const auto worst = gaitLengths(kGait1018, kGait1018Motion, kGait1018Lengths);
    EXPECT_EQ(worst.size(), 18u);
    for (const auto& [muscle, w] : worst) {
        std::cout << "gait1018 " << muscle << ": largest difference " << w.error
                  << " x OpenSim's tolerance (" << w.where << ")\n";
        EXPECT_LT(w.error, 1.0) << muscle << " " << w.where;
    }
}

const char* kWalk = "muscle-lengths/subject_walk_armless_18musc_v30000.osim";
const char* kWalkMotion = "muscle-lengths/subject_walk_armless_coordinates.mot";
const char* kWalkLengths =
    "muscle-lengths/std_testGeometryPathWrapping_subject_walk_armless_muscle_lengths.sto";

// As kWrappingPending: med_gas wraps its one segment over two cylinders (GasMed_at_shank, then
// Gastroc_at_condyles) and differs by up to 5.6 mm (311 x the tolerance): OpenSim's stored
// length uses the first pass's tangent points for the straight parts (docs/wrapping-notes.md);
// every other muscle, over one cylinder or none, agrees within 0.1 x the tolerance.
const std::set<std::string> kWalkWrappingPending = {"med_gas_l", "med_gas_r"};

TEST(ImportOsim, SubjectWalkGivesOpenSimsMuscleLengthsOverItsMotion) {
    // 40 cylinders, two knee couplers
    for (const char* f : {kWalk, kWalkMotion, kWalkLengths}) HANDEXO_REQUIRE_REFERENCE(f);
    const auto worst = gaitLengths(kWalk, kWalkMotion, kWalkLengths);
    EXPECT_EQ(worst.size(), 18u);
    for (const auto& [muscle, w] : worst) {
        const bool pending = kWalkWrappingPending.count(muscle) > 0;
        std::cout << "subject_walk " << muscle << ": largest difference " << w.error
                  << " x OpenSim's tolerance (" << w.where << ")"
                  << (pending ? " [differs from OpenSim: docs/wrapping-notes.md]" : "") << "\n";
        if (!pending) {
            EXPECT_LT(w.error, 1.0) << muscle << " " << w.where;
        }
    }
}

// ---- Lee et al.'s hand against the shipped hand model transcribed from it ---------------

const char* kLee = "lee2015/2nd_Hand_Model_Mass.osim";

// every coordinate of Lee's model at 0 but `pose`, and each coupled coordinate at its
// coupler's value (the shipped hand collapses the arm and carpals at that pose)
void setLeePose(const Model& model, SimTK::State& s, const std::map<std::string, double>& pose) {
    s.updQ() = 0;
    for (const auto& [q, v] : pose) setQ(model, s, q, v);
    for (int pass = 0; pass < 4; ++pass)
        for (const auto* c : model.componentsOf<CoordinateCouplerConstraint>()) {
            const auto& spec = c->spec();
            const double x = s.getQ()[model.built().qIndex(s, spec.independent_coordinate)];
            setQ(model, s, spec.dependent_coordinate,
                 spec.scale_factor * makeFunction(spec.functions.at(0))->calcValue(x));
        }
    model.system().realize(s, SimTK::Stage::Position);
}

// the largest differences of length and moment arm between the shipped hand's five index
// muscles and Lee's over a grid of index poses, both models with their wraps or both without
void compareLeeWithTheShippedHand(bool withWraps, double& worstLength, double& worstArm,
                                  int& wrapped) {
    ImportedModel lee = importOsimFile(referenceFile(kLee).string());
    ModelSpec handSpec = readModelFile(std::string(HANDEXO_MODELS_DIR) + "/hand.xml", importRegistry());
    if (!withWraps)
        for (ModelSpec* spec : {&lee.spec, &handSpec})
            for (std::size_t i = 0; i < spec->size(); ++i)
                if (auto* m = dynamic_cast<HillMuscleSpec*>(&spec->upd(i))) m->path_wraps.clear();
    auto leeModel = buildImported(lee);
    auto hand = std::make_unique<Model>(std::move(handSpec), importRegistry());
    const std::map<std::string, std::string> muscles = {
        {"EDC", "EDC2"}, {"EI", "EIP"}, {"FDS", "FDS2"}, {"FDP", "FDP2"}, {"FDI_radial", "RI2"}};
    const std::map<std::string, std::string> coordinates = {{"mcp_flexion", "mcp2_flexion"},
                                                            {"mcp_abduction", "mcp2_abduction"},
                                                            {"pip_flexion", "pm2_flexion"},
                                                            {"dip_flexion", "md2_flexion"}};
    SimTK::State sl = leeModel->initialState(), sh = hand->initialState();
    worstLength = 0;
    worstArm = 0;
    wrapped = 0;  // paths of the shipped hand that wrap, over the grid
    std::string whereLength, whereArm;
    for (double mcp : {0.0, 0.5, 1.0, 1.5})
        for (double abd : {-0.2, 0.0, 0.2})
            for (double pip : {0.0, 0.8, 1.5}) {
                const double dip = 0.6 * pip;
                std::map<std::string, double> handPose = {{"mcp_flexion", mcp},
                                                          {"mcp_abduction", abd},
                                                          {"pip_flexion", pip},
                                                          {"dip_flexion", dip}};
                std::map<std::string, double> leePose;
                for (const auto& [h, l] : coordinates) leePose[l] = handPose[h];
                setLeePose(*leeModel, sl, leePose);
                sh.updQ() = 0;
                for (const auto& [q, v] : handPose) setQ(*hand, sh, q, v);
                hand->system().realize(sh, SimTK::Stage::Position);
                for (const auto& [h, l] : muscles) {
                    PathAt a = pathOf(*hand, sh, h), b = pathOf(*leeModel, sl, l);
                    wrapped += a.wraps;
                    const std::string at = h + " at mcp " + std::to_string(mcp) + " abd " +
                                           std::to_string(abd) + " pip " + std::to_string(pip);
                    if (std::abs(a.length - b.length) > worstLength) {
                        worstLength = std::abs(a.length - b.length);
                        whereLength = at;
                    }
                    for (const auto& [hq, lq] : coordinates) {
                        const double e = std::abs(a.momentArms[hq] - b.momentArms[lq]);
                        if (e > worstArm) {
                            worstArm = e;
                            whereArm = at + " about " + hq;
                        }
                    }
                }
            }
    std::cout << "Lee's hand vs models/hand.xml " << (withWraps ? "with" : "without")
              << " wraps: lengths differ by at most " << worstLength << " m (" << whereLength
              << "), moment arms by " << worstArm << " m (" << whereArm << ")\n";
}

TEST(ImportOsim, LeesHandGivesTheShippedHandsPathsWithoutWraps) {
    HANDEXO_REQUIRE_REFERENCE(kLee);
    double length = 0, arm = 0;
    int wrapped = 0;
    compareLeeWithTheShippedHand(false, length, arm, wrapped);
    EXPECT_EQ(wrapped, 0);
    EXPECT_LT(length, 1e-9);
    EXPECT_LT(arm, 1e-9);
}

TEST(ImportOsim, LeesHandGivesTheShippedHandsWrappedPaths) {
    // the shipped hand carries Lee's wrap objects, the four of Lee's lunate moved onto the hand
    // by the lunate's zero-pose offset (models/hand_muscles.xml): the same surfaces in ground
    HANDEXO_REQUIRE_REFERENCE(kLee);
    double length = 0, arm = 0;
    int wrapped = 0;
    compareLeeWithTheShippedHand(true, length, arm, wrapped);
    std::cout << wrapped << " of 180 paths wrap\n";
    EXPECT_GT(wrapped, 0);
    EXPECT_LT(length, 1e-9);
    EXPECT_LT(arm, 1e-9);
}

}  // namespace
}  // namespace handexo::test
