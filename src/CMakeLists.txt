file(GLOB_RECURSE TFSPH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB_RECURSE TFSPH_HEADERS CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} *.h)

configure_file(core/Version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/core/Version.h @ONLY)

add_library(tfsph SHARED ${TFSPH_SOURCES})
add_library(tfsph::tfsph ALIAS tfsph)
target_include_directories(tfsph PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/tfsph>)
target_link_libraries(tfsph
  PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX yaml-cpp fmt::fmt ${CMAKE_DL_LIBS}
  PRIVATE ${VTK_LIBRARIES})
# -fno-math-errno: sqrt never sets errno, so the pair loops get a bare sqrt instruction.
target_compile_options(tfsph PRIVATE ${TFSPH_WARNINGS} -fno-math-errno)
if(TFSPH_NATIVE)
  target_compile_options(tfsph PUBLIC -march=native)
endif()
target_compile_definitions(tfsph PRIVATE
  TFSPH_VERSION="${PROJECT_VERSION}"
  TFSPH_SOURCE_ETC="${PROJECT_SOURCE_DIR}/etc"
  TFSPH_INSTALL_ETC="${CMAKE_INSTALL_FULL_DATADIR}/tfsph/etc")
set_target_properties(tfsph PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
vtk_module_autoinit(TARGETS tfsph MODULES ${VTK_LIBRARIES})

install(TARGETS tfsph EXPORT tfsphTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/generated/core/Version.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/tfsph/core)
foreach(h ${TFSPH_HEADERS})
  get_filename_component(dir ${h} DIRECTORY)
  install(FILES ${h} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/tfsph/${dir})
endforeach()

# The mixture's pair force is evaluated once from each side of a pair and must be the same
# number with the opposite sign (momentum conserved to round-off): no fused multiply-add that the
# compiler might form on one side only (-march=native).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/solvers/interactions/TwoFluidMixture.cpp
                            PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
