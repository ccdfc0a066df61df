// OpenSim's muscle models as handexo's: Thelen's parameters carried over; Millard, Schutte and
// Delp substituted with a note; a disabled muscle left out; the path's points and wraps.

#include "ImportTestSupport.h"
#include "handexo/muscles/DeGrooteMuscleSpec.h"
#include "handexo/muscles/HillMuscleSpec.h"

namespace handexo::test {
namespace {

const std::string kPath =
    "<GeometryPath name=\"path\"><PathPointSet><objects>"
    "<PathPoint name=\"o\"><socket_parent_frame>/ground</socket_parent_frame><location>0 1 0"
    "</location></PathPoint>"
    "<PathPoint name=\"i\"><socket_parent_frame>/bodyset/b</socket_parent_frame><location>0 -0.1 0"
    "</location></PathPoint></objects></PathPointSet></GeometryPath>";

std::string muscle(const std::string& type, const std::string& properties) {
    return "<" + type + " name=\"m\">" + kPath +
           "<max_isometric_force>300</max_isometric_force><optimal_fiber_length>0.1"
           "</optimal_fiber_length><tendon_slack_length>0.2</tendon_slack_length>" +
           properties + "</" + type + ">";
}

ImportedModel withMuscle(const std::string& m) {
    return importText(
        osim40600(osimBody("b"), osimJoint("PinJoint", "j", "b", osimCoordinate("q")), m));
}

TEST(ImportMuscles, ThelenBecomesAHillMuscleWithItsParameters) {
    const ImportedModel m = withMuscle(
        muscle("Thelen2003Muscle",
               "<pennation_angle_at_optimal>0.2</pennation_angle_at_optimal><FmaxTendonStrain>0.05"
               "</FmaxTendonStrain><KshapeActive>0.4</KshapeActive><Af>0.3</Af>"
               "<max_contraction_velocity>8</max_contraction_velocity>"
               "<ignore_tendon_compliance>true</ignore_tendon_compliance>"));
    const auto* h = m.spec.findAs<HillMuscleSpec>("m");
    ASSERT_TRUE(h);
    EXPECT_EQ(h->max_isometric_force, 300);
    EXPECT_EQ(h->optimal_fiber_length, 0.1);
    EXPECT_EQ(h->tendon_slack_length, 0.2);
    EXPECT_EQ(h->pennation_angle, 0.2);
    EXPECT_EQ(h->fmax_tendon_strain, 0.05);
    EXPECT_EQ(h->kshape_active, 0.4);
    EXPECT_EQ(h->kshape_passive, 5);  // OpenSim 4's class default, not handexo's legacy 4
    EXPECT_EQ(h->max_contraction_velocity, 8);
    EXPECT_EQ(h->tendon, "rigid");
    ASSERT_EQ(h->path_points.size(), 2u);
    EXPECT_EQ(h->path_points[1].body, "b");
    EXPECT_EQ(countNotes(m, TranslationNoteKind::LeftOut), 0u);
    auto model = buildImported(m);
    // the path's length at the default pose: ground (0 1 0) to b's (0 -0.1 0), b at the origin
    SimTK::State s = model->initialState();
    model->system().realize(s, SimTK::Stage::Position);
    EXPECT_NEAR(model->findComponentAs<Muscle>("m")->bindPath(*model).calcLength(s), 1.1, 1e-12);
}

TEST(ImportMuscles, MillardBecomesADeGrooteMuscleWithANote) {
    const ImportedModel m = withMuscle(
        muscle("Millard2012EquilibriumMuscle",
               "<TendonForceLengthCurve><strain_at_one_norm_force>0.04</strain_at_one_norm_force>"
               "</TendonForceLengthCurve>"));
    const auto* d = m.spec.findAs<DeGrooteMuscleSpec>("m");
    ASSERT_TRUE(d);
    EXPECT_EQ(d->tendon_strain_at_one_norm_force, 0.04);
    EXPECT_EQ(d->passive_fiber_strain_at_one_norm_force, 0.7);  // Millard's default
    const auto notes = notesOf(m.notes, TranslationNoteKind::Substituted);
    ASSERT_FALSE(notes.empty());
    EXPECT_NE(notes[0].str().find("<DeGrooteMuscle>"), std::string::npos);
    EXPECT_NO_THROW(buildImported(m));
}

TEST(ImportMuscles, SchutteAndDelpBecomeHillMusclesWithANote) {
    for (const char* type : {"Schutte1993Muscle", "Delp1990Muscle"}) {
        const ImportedModel m = withMuscle(muscle(type, ""));
        ASSERT_TRUE(m.spec.findAs<HillMuscleSpec>("m")) << type;
        const auto notes = notesOf(m.notes, TranslationNoteKind::Substituted);
        ASSERT_FALSE(notes.empty()) << type;
        EXPECT_NE(notes[0].str().find(type), std::string::npos) << notes[0].str();
    }
}

TEST(ImportMuscles, ADisabledMuscleIsLeftOut) {
    const ImportedModel m =
        withMuscle(muscle("Thelen2003Muscle", "<appliesForce>false</appliesForce>"));
    EXPECT_FALSE(m.spec.find("m"));
    ASSERT_EQ(countNotes(m, TranslationNoteKind::LeftOut), 1u);
    EXPECT_NE(notesOf(m.notes, TranslationNoteKind::LeftOut)[0].str().find("m.osim:"),
              std::string::npos);
}

}  // namespace
}  // namespace handexo::test
