# NLopt (Debian libnlopt-cxx-dev) for the derivative-free tuning search (BoxSearch.cpp)
find_package(PkgConfig REQUIRED)
pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt_cxx)
handexo_add_library(NAME studies SIMBODY_PCH
    SOURCES
        src/BoxSearch.cpp
        src/Calibration.cpp
        src/CalibrationReport.cpp
        src/DirectLoadSharingSolver.cpp
        src/HybridStudy.cpp
        src/IpoptLoadSharingSolver.cpp
        src/IpoptStatus.cpp
        src/LeastSquares.cpp
        src/LoadSharingAnalysis.cpp
        src/LoadSharingProblem.cpp
        src/LoadSharingResult.cpp
        src/LoadSharingSettings.cpp
        src/LoadSharingSolverFactory.cpp
        src/MotionPhases.cpp
        src/MotorWork.cpp
        src/ParametricStudy.cpp
        src/PrescribedCoordinate.cpp
        src/Recorder.cpp
        src/Report.cpp
        src/RunBatch.cpp
        src/RunFiles.cpp
        src/RunParameters.cpp
        src/RunSummary.cpp
        src/RunWatchdog.cpp
        src/StateRecorder.cpp
        src/StudyEdits.cpp
        src/StudyIntegrator.cpp
        src/StudyParameter.cpp
        src/StudyRunner.cpp
        src/StudyScenario.cpp
        src/StudySettings.cpp
        src/StudyWatch.cpp
        src/StudyTypes.cpp
        src/Sweep.cpp
        src/SweepPlan.cpp
        src/SweepSummary.cpp
        src/TargetFit.cpp
        src/TensionFeedback.cpp
        src/Trajectory.cpp
        src/Tuning.cpp
        src/TuningReport.cpp
    PUBLIC_DEPS handexo::controllers handexo::muscles handexo::core handexo::signal Eigen3::Eigen
    PRIVATE_DEPS PkgConfig::IPOPT PkgConfig::NLOPT)
