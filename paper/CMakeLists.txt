# The paper's own study (Zhou, Mont, Adamovich, section 3.2): the comparison with the paper's
# statements, the stability maps and the paper's figures. Everything general stays in studies/.
handexo_add_library(NAME paper
    SOURCES src/PaperFigures.cpp src/PaperReport.cpp src/PaperRobustness.cpp src/PaperSnapshots.cpp
        src/StabilityMap.cpp
    PUBLIC_DEPS handexo::viewer handexo::studies handexo::signal)
