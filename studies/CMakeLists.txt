handexo_add_library(NAME studies SIMBODY_PCH
    SOURCES
        src/DirectLoadSharingSolver.cpp
        src/HybridStudy.cpp
        src/IpoptLoadSharingSolver.cpp
        src/LoadSharingProblem.cpp
        src/LoadSharingResult.cpp
        src/LoadSharingSettings.cpp
        src/LoadSharingAnalysis.cpp
        src/LoadSharingSolverFactory.cpp
        src/MotorWork.cpp
        src/ParametricStudy.cpp
        src/PrescribedCoordinate.cpp
        src/Recorder.cpp
        src/Report.cpp
        src/RunFiles.cpp
        src/RunParameters.cpp
        src/RunSummary.cpp
        src/StateRecorder.cpp
        src/StudyIntegrator.cpp
        src/StudyRunner.cpp
        src/StudySettings.cpp
        src/StudyTypes.cpp
        src/Sweep.cpp
        src/SweepPlan.cpp
        src/SweepSummary.cpp
        src/TensionFeedback.cpp
        src/Trajectory.cpp
    PUBLIC_DEPS handexo::controllers handexo::muscles handexo::core Eigen3::Eigen
    PRIVATE_DEPS PkgConfig::IPOPT)
