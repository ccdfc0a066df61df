# A researcher's own study program, built against the installed handexo package:
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=<handexo install prefix>
cmake_minimum_required(VERSION 3.25)
project(my_handexo_study LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(handexo REQUIRED)
add_executable(my_study my_study.cpp)
target_link_libraries(my_study PRIVATE handexo::studies)
