# The sparsification methods by name (rsec::sparsify): one folder per
# method, the registry, the stages that follow a contracting method.
# Depends on core (and core's OMPL part, for SPARS2); knows nothing of
# files, command lines or batches. A method's folder is picked up here
# without a list to edit.
file(GLOB_RECURSE sparsify_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(rsec_sparsify ${sparsify_sources})
add_library(rsec::sparsify ALIAS rsec_sparsify)
set_target_properties(rsec_sparsify PROPERTIES EXPORT_NAME sparsify)
target_include_directories(rsec_sparsify PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
                                         PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rsec_sparsify PUBLIC rsec_core rsec_core_ompl nlohmann_json::nlohmann_json)
