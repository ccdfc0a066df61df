# The translation between OpenSim models (OsimModel, opensim/) and handexo models (ModelSpec of
# core's and muscles' types): `handexo import`, `<include file="X.osim"/>`, `handexo export`.
handexo_add_library(NAME osimtranslate
    SOURCES
        src/ImportOsim.cpp src/TranslationNote.cpp src/ImportContext.cpp src/ImportFunctions.cpp
        src/ImportBodies.cpp src/ImportWrapObjects.cpp src/ImportJoints.cpp
        src/ImportCoordinates.cpp src/ImportConstraints.cpp src/ImportForces.cpp
        src/ImportMuscles.cpp src/ImportPaths.cpp src/ImportMarkers.cpp src/OsimInclude.cpp
        src/ImportOsimFile.cpp
        src/ExportOsim.cpp src/ExportContext.cpp src/ExportFunctions.cpp src/ExportBodies.cpp
        src/ExportJoints.cpp src/ExportForces.cpp src/ExportMuscles.cpp src/ExportOsimFile.cpp
        src/ExportMotion.cpp
    PUBLIC_DEPS handexo::opensim handexo::muscles handexo::core handexo::base)
