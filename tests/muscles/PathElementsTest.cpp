// A muscle path's elements: PathPoint, ConditionalPathPoint and MovingPathPoint in file order,
// PathWrap, their checks and references at their lines, and the one conversion of a wrap's
// range.

#include <gtest/gtest.h>

#include "MuscleTestSupport.h"
#include "PathWrapRange.h"
#include "TestSupport.h"
#include "handexo/muscles/HillMuscle.h"

namespace handexo {
namespace {

// a two-link arm; the muscle's element starts on line 7
std::string withMuscle(const std::string& children) {
    return R"(<handexo version="1">
  <Body name="arm" mass="1" inertia="0.01 0.01 0.01 0 0 0"/>
  <PinJoint name="elbow" parent="ground" child="arm" axis="0 0 1" coordinate="q"/>
  <Body name="hand" mass="0.5" inertia="0.01 0.01 0.01 0 0 0"/>
  <PinJoint name="wrist" parent="arm" child="hand" location_in_parent="0 -0.3 0" axis="0 0 1"/>
  <WrapCylinder name="pulley" body="arm" radius="0.02" length="0.05"/>
  <HillMuscle name="m" max_isometric_force="10" optimal_fiber_length="0.1" tendon_slack_length="0.1">
)" + children +
           "\n  </HillMuscle>\n</handexo>\n";
}

const char* kEveryKind = R"(    <PathPoint body="ground" location="0.05 0 0"/>
    <ConditionalPathPoint body="arm" location="0.03 -0.1 0" coordinate="q" range="0.5 2"/>
    <MovingPathPoint body="arm" x_coordinate="q" y_coordinate="wrist">
      <Function type="linear" coefficients="0.01 0.02"/>
      <Function type="simm_spline" x="-1 0 1" y="-0.2 -0.25 -0.2"/>
      <Function type="constant" value="0.001"/>
    </MovingPathPoint>
    <PathPoint body="hand" location="0 -0.05 0"/>
    <PathWrap wrap="pulley" method="midpoint" range="2 4"/>)";

std::string buildError(const std::string& children) {
    const Registry r = test::muscleRegistry();
    return test::inputErrorOf([&] { test::buildModel(withMuscle(children), r, "path.xml"); });
}

TEST(PathElements, EveryKindOfPointIsReadInFileOrder) {
    const Registry r = test::muscleRegistry();
    const ModelSpec spec = readModelString(withMuscle(kEveryKind), r, "path.xml");
    const auto& m = *spec.findAs<HillMuscleSpec>("m");
    ASSERT_EQ(m.path_points.size(), 4u);
    EXPECT_EQ(m.path_points[0].kind, PathPointKind::Fixed);
    EXPECT_EQ(m.path_points[1].kind, PathPointKind::Conditional);
    EXPECT_EQ(m.path_points[1].coordinate, "q");
    EXPECT_EQ(m.path_points[1].range, (std::vector<double>{0.5, 2}));
    EXPECT_EQ(m.path_points[2].kind, PathPointKind::Moving);
    EXPECT_EQ(m.path_points[2].x_coordinate, "q");
    EXPECT_EQ(m.path_points[2].z_coordinate, "");
    ASSERT_EQ(m.path_points[2].functions.size(), 3u);
    EXPECT_EQ(m.path_points[2].functions[1].type, "simm_spline");
    EXPECT_EQ(m.path_points[3].kind, PathPointKind::Fixed);
    ASSERT_EQ(m.path_wraps.size(), 1u);
    EXPECT_EQ(m.path_wraps[0].wrap, "pulley");
    EXPECT_EQ(m.path_wraps[0].method, "midpoint");
    EXPECT_EQ(m.path_wraps[0].range, (std::vector<double>{2, 4}));
    // and the model builds
    const Model model(spec, r);
    EXPECT_EQ(model.findComponentAs<HillMuscle>("m")->bindPath(model).getNumWraps(), 1);
}

TEST(PathElements, APathWritesAndReadsBackInOrder) {
    const Registry r = test::muscleRegistry();
    const ModelSpec spec = readModelString(withMuscle(kEveryKind), r, "path.xml");
    const std::string xml = writeModelXml(spec, r);
    const ModelSpec back = readModelString(xml, r, "back.xml");
    EXPECT_TRUE(sameSpec(r, *spec.find("m"), *back.find("m")));
    const std::size_t conditional = xml.find("<ConditionalPathPoint"),
                      moving = xml.find("<MovingPathPoint"), wrap = xml.find("<PathWrap");
    EXPECT_LT(xml.find("<PathPoint"), conditional);
    EXPECT_LT(conditional, moving);
    EXPECT_LT(moving, xml.rfind("<PathPoint"));
    EXPECT_LT(xml.rfind("<PathPoint"), wrap);
}

TEST(PathElements, BadPointsAreReportedAtTheirLines) {
    const std::string message = buildError(R"(    <PathPoint body="ground" location="0.05 0 0"/>
    <ConditionalPathPoint body="arm" location="0 -0.1 0" coordinate="q" range="2 1"/>
    <ConditionalPathPoint body="arm" location="0 -0.1 0" coordinate="q" range="1"/>
    <MovingPathPoint body="arm" x_coordinate="q">
      <Function type="linear" coefficients="0.01 0.02"/>
      <Function type="simm_spline" x="0 1" y="0"/>
    </MovingPathPoint>
    <PathPoint body="hand" location="0 -0.05 0"/>)");
    for (const char* expected :
         {"path.xml:9: error: HillMuscle 'm': ConditionalPathPoint 2: range lo 2 must not "
          "exceed hi 1",
          "path.xml:10: error: HillMuscle 'm': ConditionalPathPoint 3: range must be two numbers, "
          "lo hi (got 1)",
          "path.xml:11: error: HillMuscle 'm': MovingPathPoint 4: needs 3 <Function> children, x, "
          "y and z (got 2)"})
        EXPECT_NE(message.find(expected), std::string::npos) << expected << "\n" << message;
}

TEST(PathElements, BadFunctionsAreReportedAtTheFunction) {
    const std::string message = buildError(R"(    <PathPoint body="ground" location="0.05 0 0"/>
    <MovingPathPoint body="arm" x_coordinate="q">
      <Function type="linear" coefficients="0.01 0.02"/>
      <Function type="simm_spline" x="0 1" y="0"/>
      <Function type="constant" value="0"/>
    </MovingPathPoint>
    <PathPoint body="hand" location="0 -0.05 0"/>)");
    EXPECT_NE(message.find("path.xml:11: error: HillMuscle 'm': MovingPathPoint 2: the y "
                           "<Function>: "),
              std::string::npos)
        << message;
}

TEST(PathElements, APathNeedsTwoPointsThatAreAlwaysInIt) {
    const std::string message = buildError(R"(    <PathPoint body="ground" location="0.05 0 0"/>
    <ConditionalPathPoint body="hand" location="0 -0.05 0" coordinate="q" range="0 1"/>)");
    EXPECT_NE(message.find("path.xml:7: error: HillMuscle 'm': needs at least 2 points that are "
                           "always in the path (<PathPoint> or <MovingPathPoint>; got 1)"),
              std::string::npos)
        << message;
}

TEST(PathElements, UnknownCoordinatesAndWrapObjectsAreReportedWithTheClosestName) {
    const std::string message = buildError(R"(    <PathPoint body="ground" location="0.05 0 0"/>
    <ConditionalPathPoint body="arm" location="0 -0.1 0" coordinate="wirst" range="0 1"/>
    <MovingPathPoint body="arm" z_coordinate="elbow">
      <Function type="constant" value="0"/><Function type="constant" value="-0.1"/>
      <Function type="linear" coefficients="0.01 0"/>
    </MovingPathPoint>
    <PathPoint body="hand" location="0 -0.05 0"/>
    <PathWrap wrap="puley"/>
    <PathWrap wrap="arm"/>)");
    for (const char* expected :
         {"path.xml:9: error: HillMuscle 'm': ConditionalPathPoint 2: coordinate 'wirst' names "
          "no coordinate; did you mean 'wrist'?",
          "path.xml:10: error: HillMuscle 'm': MovingPathPoint 3: z_coordinate 'elbow' names no "
          "coordinate ('elbow' is a PinJoint)",
          "path.xml:15: error: HillMuscle 'm': PathWrap 1: wrap 'puley' names no wrap object; did "
          "you mean 'pulley'?",
          "path.xml:16: error: HillMuscle 'm': PathWrap 2: wrap 'arm' names no wrap object ('arm' "
          "is a Body)"})
        EXPECT_NE(message.find(expected), std::string::npos) << expected << "\n" << message;
}

TEST(PathElements, BadWrapMethodsAndRangesAreReportedAtThePathWrap) {
    const std::string message = buildError(R"(    <PathPoint body="ground" location="0.05 0 0"/>
    <PathPoint body="arm" location="0 -0.1 0"/>
    <PathPoint body="hand" location="0 -0.05 0"/>
    <PathWrap wrap="pulley" method="fan"/>
    <PathWrap wrap="pulley" range="2 4"/>
    <PathWrap wrap="pulley" range="2 2"/>
    <PathWrap wrap="pulley" range="-1 2"/>
    <PathWrap wrap="pulley" range="1.5 3"/>)");
    for (const char* expected :
         {"path.xml:11: error: HillMuscle 'm': PathWrap 1 ('pulley'): ellipsoid wrap method must "
          "be hybrid, midpoint or axial",
          "path.xml:12: error: HillMuscle 'm': PathWrap 2 ('pulley'): range 2 4 must satisfy 1 <= "
          "FIRST < LAST <= 3 (the path's points, 1-based)",
          "path.xml:13: error: HillMuscle 'm': PathWrap 3 ('pulley'): range 2 2 must satisfy",
          "path.xml:14: error: HillMuscle 'm': PathWrap 4 ('pulley'): range -1 2 must satisfy",
          "path.xml:15: error: HillMuscle 'm': PathWrap 5 ('pulley'): range must be two whole "
          "numbers FIRST LAST"})
        EXPECT_NE(message.find(expected), std::string::npos) << expected << "\n" << message;
}

TEST(PathElements, AWrapsRangeShrinksToThePointsInThePath) {
    using detail::findActiveRange;
    // five points, all in the path: 1-based 2..4 is 0-based 1..3
    std::optional<PathPointRange> r = findActiveRange({2, 4}, {1, 1, 1, 1, 1});
    ASSERT_TRUE(r);
    EXPECT_EQ(r->first, 1);
    EXPECT_EQ(r->last, 3);
    // point 2 out of the path: the range starts at point 3, which is the second in the path
    r = findActiveRange({2, 4}, {1, 0, 1, 1, 1});
    ASSERT_TRUE(r);
    EXPECT_EQ(r->first, 1);
    EXPECT_EQ(r->last, 2);
    // points 2 and 4 out: only point 3 left in 2..4, nothing to wrap
    EXPECT_FALSE(findActiveRange({2, 4}, {1, 0, 1, 0, 1}));
    // the whole path over the points in it
    r = findActiveRange({1, 5}, {1, 0, 1, 1, 0});
    ASSERT_TRUE(r);
    EXPECT_EQ(r->first, 0);
    EXPECT_EQ(r->last, 2);
    EXPECT_EQ(detail::getPathWrapRange(PathWrapSpec{}, 5).last, 5);
}

// a plugin's muscle spec with points and no wraps (examples/LinearMuscle.cpp)
struct PlainSpec : SpecOf<PlainSpec> {
    static constexpr const char* kTypeName = "Plain";
    std::vector<PathPointSpec> path_points;
};

TEST(PathElements, APluginsSpecWithoutWrapsTakesEveryKindOfPoint) {
    auto t = AttributeTable::forRecord<PlainSpec>();
    addPathPoints<PlainSpec>(*t);
    std::vector<std::string> tags;
    for (const ChildList& c : t->childLists()) tags.push_back(c.tag);
    EXPECT_EQ(tags,
              (std::vector<std::string>{"PathPoint", "ConditionalPathPoint", "MovingPathPoint"}));
}

}  // namespace
}  // namespace handexo
