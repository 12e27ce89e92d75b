# A project that uses rsec's algorithms alone: C++ only, and it needs
# neither TBB, HDF5 nor assimp.
cmake_minimum_required(VERSION 3.25)
project(rsec_consumer_core LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(rsec 0.2 REQUIRED COMPONENTS core)
if(TARGET rsec::io OR TARGET rsec::parallel)
  message(FATAL_ERROR "COMPONENTS core brought in more than rsec::core")
endif()
add_executable(sparsify_boxes main.cpp)
target_link_libraries(sparsify_boxes PRIVATE rsec::core)
