# A C++ program of a mocap user, built out of tree against an installed prefix
# (TestInstalledPackage.cmake): find_package(Mocap) and its targets; a headless program, it
# links the data module alone.
cmake_minimum_required(VERSION 3.16)
project(MocapConsumer LANGUAGES C CXX)
find_package(Mocap 0.1 REQUIRED)
add_executable(consumer consumer.cxx)
target_link_libraries(consumer PRIVATE Mocap::Core Mocap::Filters)
if (NOT TARGET Mocap::Rendering)
  message(FATAL_ERROR "find_package(Mocap) gave no Mocap::Rendering")
endif ()
