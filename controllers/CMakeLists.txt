handexo_add_library(NAME controllers SIMBODY_PCH
    SOURCES src/ControlLaw.cpp src/Controller.cpp src/ControllerImpl.cpp src/Controllers.cpp
    PUBLIC_DEPS handexo::devices)
