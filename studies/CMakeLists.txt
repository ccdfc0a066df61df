handexo_add_library(NAME studies SIMBODY_PCH
    SOURCES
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
        src/SweepSummary.cpp
        src/Trajectory.cpp
    PUBLIC_DEPS handexo::controllers handexo::muscles handexo::core handexo::signal Eigen3::Eigen
    PRIVATE_DEPS PkgConfig::IPOPT)
