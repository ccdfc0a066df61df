// One passive 1.5 s hybrid ID/FD run of the paper's study (load sharing at every 1 ms frame, the
// direct solver), split into integration, inverse dynamics, muscles + load sharing and recording.
//
//   build/bench/handexo_bench_study --benchmark_repetitions=3
//   --benchmark_report_aggregates_only=true
//
// Counters (seconds per run): integration_s, inverse_dynamics_s, load_sharing_s, recording_s;
// and the integrator's steps and realizations per run.
#include <benchmark/benchmark.h>

#include "handexo/base/XmlModel.h"
#include "handexo/core/Model.h"
#include "handexo/studies/HybridStudy.h"
#include "handexo/studies/StateRecorder.h"
#include "handexo/studies/StudyTypes.h"

using namespace handexo;

namespace {

void runStudy(benchmark::State& state, const std::string& file) {
    Registry registry;
    registerAllTypes(registry);
    Model model(readModelFile(std::string(HANDEXO_MODELS_DIR) + "/studies/" + file, registry),
                registry);
    HybridStudy study(model);
    double integration = 0, inverse = 0, sharing = 0, recording = 0, steps = 0, realizations = 0;
    for (auto _ : state) {
        const StudyRun run = study.run(model.initialState());
        const auto& t = run.summary["timing"];
        integration += t["integration_s"].get<double>();
        inverse += t["inverse_dynamics_s"].get<double>();
        sharing += t["muscles_and_load_sharing_s"].get<double>();
        recording += t["recording_s"].get<double>();
        steps += t["integrator_steps"].get<double>();
        realizations += t["realizations"].get<double>();
    }
    const double n = double(state.iterations());
    state.counters["integration_s"] = integration / n;
    state.counters["inverse_dynamics_s"] = inverse / n;
    state.counters["load_sharing_s"] = sharing / n;
    state.counters["recording_s"] = recording / n;
    state.counters["steps"] = steps / n;
    state.counters["realizations"] = realizations / n;
}

void PassiveRun(benchmark::State& state) {
    runStudy(state, "paper_passive.xml");
}
void AdmittanceRun(benchmark::State& state) {
    runStudy(state, "paper_admittance.xml");
}

// what recording the states (states.csv, for the viewer) adds to a run: a row a frame, 1501 frames
void RecordStates(benchmark::State& state) {
    Registry registry;
    registerAllTypes(registry);
    Model model(
        readModelFile(std::string(HANDEXO_MODELS_DIR) + "/studies/paper_passive.xml", registry),
        registry);
    const StateRecorder recorder(model);
    const SimTK::State& s = model.initialState();
    for (auto _ : state) {
        Table table = recorder.makeTable();
        table.reserve(1501);
        for (int frame = 0; frame < 1501; ++frame) recorder.record(s, table);
        benchmark::DoNotOptimize(table);
    }
}

}  // namespace

BENCHMARK(RecordStates)->Unit(benchmark::kMicrosecond);
BENCHMARK(PassiveRun)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(AdmittanceRun)->Unit(benchmark::kMillisecond)->Iterations(1);
