# Every library's component types in one registry (AllTypes.h).
handexo_add_library(NAME types
    SOURCES src/AllTypes.cpp
    PUBLIC_DEPS handexo::batch handexo::analyses handexo::study handexo::controllers
        handexo::devices handexo::osimtranslate handexo::muscles handexo::core)
