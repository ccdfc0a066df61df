# One run: the hybrid ID/FD study as named stages, its settings, prescribed motions, the
# per-frame analysis interface, the report, the summary, the watchdog and the run's files.
handexo_add_library(NAME study SIMBODY_PCH
    SOURCES
        src/HybridStudy.cpp
        src/MotionPhases.cpp
        src/PrescribedCoordinate.cpp
        src/Recorder.cpp
        src/Report.cpp
        src/RunColumns.cpp
        src/RunFiles.cpp
        src/RunParameters.cpp
        src/RunSummary.cpp
        src/RunWatchdog.cpp
        src/StateRecorder.cpp
        src/StudyEdit.cpp
        src/StudyFileRun.cpp
        src/StudyIntegrator.cpp
        src/StudyRunner.cpp
        src/StudySettings.cpp
        src/StudyStepper.cpp
        src/StudyTypes.cpp
        src/StudyWatch.cpp
        src/SummaryKeys.cpp
        src/Trajectory.cpp
    PUBLIC_DEPS handexo::controllers handexo::muscles handexo::core)
