#include <gtest/gtest.h>

#include "handexo/base/ModelSpec.h"
#include "handexo/core/Body.h"

using namespace handexo;

TEST(ModelSpec, CopiesAreDeepAndIndependent) {
    ModelSpec a;
    BodySpec b;
    b.name = "b";
    b.mass = 1;
    a.add(b);
    ModelSpec copy = a;
    static_cast<BodySpec*>(copy.upd("b"))->mass = 2;
    EXPECT_EQ(a.findAs<BodySpec>("b")->mass, 1);
    EXPECT_EQ(copy.findAs<BodySpec>("b")->mass, 2);
    EXPECT_EQ(copy.names(), std::vector<std::string>{"b"});
    EXPECT_EQ(a.find("missing"), nullptr);
}
