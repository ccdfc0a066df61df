handexo_add_library(NAME studies SIMBODY_PCH
    SOURCES
        src/DirectLoadSharingSolver.cpp
        src/HybridStudy.cpp
        src/IpoptLoadSharingSolver.cpp
        src/LoadSharingProblem.cpp
        src/LoadSharingResult.cpp
        src/LoadSharingSettings.cpp
        src/LoadSharingSolverFactory.cpp
        src/ParametricStudy.cpp
        src/PrescribedCoordinate.cpp
        src/RunFiles.cpp
        src/RunWatchdog.cpp
        src/StudyIntegrator.cpp
        src/StudySettings.cpp
        src/StudySummary.cpp
        src/StudyWatch.cpp
        src/StudyTypes.cpp
        src/Sweep.cpp
        src/SweepPlan.cpp
        src/SweepSummary.cpp
        src/Trajectory.cpp
    PUBLIC_DEPS handexo::controllers handexo::muscles handexo::core Eigen3::Eigen
    PRIVATE_DEPS PkgConfig::IPOPT)
