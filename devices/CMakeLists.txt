handexo_add_library(NAME devices SIMBODY_PCH
    SOURCES src/DeviceTypes.cpp src/GearTrain.cpp src/FollowerWeights.cpp src/LinearCoupling.cpp src/LoadCell.cpp src/Motor.cpp
            src/RingBushing.cpp src/RingBushingImpl.cpp
    PUBLIC_DEPS handexo::core)
