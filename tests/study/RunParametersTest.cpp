// The parameters block of summary.json: State-held attributes as the run's State holds them,
// settings elements as the run has them.

#include <gtest/gtest.h>

#include "RunParameters.h"
#include "TestSupport.h"
#include "handexo/base/Registry.h"
#include "handexo/base/XmlModel.h"
#include "handexo/core/Model.h"
#include "handexo/study/HybridStudy.h"
#include "handexo/types/AllTypes.h"

using namespace handexo;

TEST(RunParameters, ReadsTheStateAndTheSettings) {
    const auto r = allTypes();
    ModelSpec spec =
        readModelFile(std::string(HANDEXO_MODELS_DIR) + "/studies/paper_admittance.xml", r);
    setAttribute(r, *spec.upd("study"), "duration", "0.01");
    Model model(spec, r);
    // a sweep's edit: in the State only, the built model keeps its spec
    ModelSpec edited = spec;
    setAttribute(r, *edited.upd("controller"), "m", "0.5");
    setAttribute(r, *edited.upd("load_sharing"), "w", "50");
    SimTK::State s = model.initialState();
    model.applyStateParameters(*edited.find("controller"), s);
    const nlohmann::json p = HybridStudy(model, edited).run(s).summary["parameters"];
    EXPECT_EQ(p["controller"]["type"], "AdmittanceController");
    EXPECT_EQ(p["controller"]["m"], 0.5);
    EXPECT_EQ(p["controller"]["kp"], 1.0);
    EXPECT_EQ(p["motor"]["damping"], 0.1066);
    EXPECT_EQ(p["index_ring"]["stiffness"], (std::vector<double>{500, 10000, 10000}));
    EXPECT_EQ(p["load_sharing"]["w"], 50.0);
    EXPECT_EQ(p["load_sharing"]["solver"], "auto");
    EXPECT_EQ(p["load_sharing"]["tension_feedback"], true);
    EXPECT_EQ(p["study"]["duration"], 0.01);
    EXPECT_FALSE(p.contains("gears"));  // nothing of it in the State
}
