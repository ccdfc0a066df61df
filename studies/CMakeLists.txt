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
        src/LoadSharingProblem.cpp
        src/LoadSharingResult.cpp
        src/LoadSharingSettings.cpp
        src/LoadSharingSolverFactory.cpp
        src/ParametricStudy.cpp
        src/PrescribedCoordinate.cpp
        src/RunBatch.cpp
        src/RunFiles.cpp
        src/StudyIntegrator.cpp
        src/StudySettings.cpp
        src/StudyParameter.cpp
        src/StudySummary.cpp
        src/StudyTypes.cpp
        src/Sweep.cpp
        src/SweepPlan.cpp
        src/StudyScenario.cpp
        src/SweepSummary.cpp
        src/Trajectory.cpp
        src/Tuning.cpp
        src/TuningReport.cpp
    PUBLIC_DEPS handexo::controllers handexo::muscles handexo::core handexo::signal Eigen3::Eigen
    PRIVATE_DEPS PkgConfig::IPOPT PkgConfig::NLOPT)
