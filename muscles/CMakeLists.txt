handexo_add_library(NAME muscles SIMBODY_PCH
    SOURCES
        src/AppliedTension.cpp src/DeGrooteCurves.cpp src/DeGrooteMuscle.cpp src/HillMuscle.cpp src/Muscle.cpp src/MuscleFiber.cpp src/MusclePath.cpp
        src/MuscleTypes.cpp src/PathTensionForce.cpp src/ThelenCurves.cpp
        src/EllipsoidClosestPoint.cpp src/WrapCylinder.cpp src/WrapEllipsoid.cpp src/WrapResult.cpp
        src/WrapSphere.cpp src/WrapTorus.cpp src/WrappedPath.cpp
        src/BindPath.cpp src/PathElements.cpp src/PathForces.cpp src/PathStations.cpp
        src/PathWrapRange.cpp src/WrapObject.cpp src/WrapObjectTypes.cpp
    PUBLIC_DEPS handexo::core)
