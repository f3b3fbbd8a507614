include(GoogleTest)
set(TFSPH_TEST_SCRATCH ${CMAKE_CURRENT_BINARY_DIR}/scratch)

function(tfsph_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE tfsph GTest::gtest_main ${VTK_LIBRARIES})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    TFSPH_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    TFSPH_TEST_SCRATCH_DIR="${TFSPH_TEST_SCRATCH}/${name}"
    TFSPH_TEST_BIN_DIR="${PROJECT_BINARY_DIR}/applications")
  target_compile_options(${name} PRIVATE ${TFSPH_WARNINGS})
  vtk_module_autoinit(TARGETS ${name} MODULES ${VTK_LIBRARIES})
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

file(GLOB UNIT_SOURCES CONFIGURE_DEPENDS unit/*.cpp)
tfsph_test(tfsphUnitTests unit ${UNIT_SOURCES})
file(GLOB VALIDATION_SOURCES CONFIGURE_DEPENDS validation/*.cpp)
tfsph_test(tfsphValidationTests validation ${VALIDATION_SOURCES})
file(GLOB REGRESSION_SOURCES CONFIGURE_DEPENDS regression/*.cpp)
tfsph_test(tfsphRegressionTests regression ${REGRESSION_SOURCES})

foreach(tutorial damBreak2D damBreak3D hydrostaticTank2D poiseuille2D granularCollapse2D cohesiveCut2D
        saturatedColumn2D submergedCollapse2D wallJetScour2D impingingJet2D impingingJet3D)
  add_test(NAME tutorialSmoke.${tutorial}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/regression/tutorialSmoke.sh
            $<TARGET_FILE:tfsphSolver> $<TARGET_FILE:tfsphCheckCase>
            ${PROJECT_SOURCE_DIR}/tutorials/${tutorial} ${TFSPH_TEST_SCRATCH}/smoke/${tutorial})
  set_tests_properties(tutorialSmoke.${tutorial} PROPERTIES LABELS regression)
endforeach()

add_test(NAME pluginFromInstalledPackage
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/regression/pluginInstall.sh
          ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}/tutorials/pluginEOS ${TFSPH_TEST_SCRATCH}/plugin)
set_tests_properties(pluginFromInstalledPackage PROPERTIES LABELS regression TIMEOUT 600)
add_test(NAME pluginDragFromInstalledPackage
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/regression/pluginDragInstall.sh
          ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}/tutorials/pluginDrag
          ${TFSPH_TEST_SCRATCH}/pluginDrag)
set_tests_properties(pluginDragFromInstalledPackage PROPERTIES LABELS regression TIMEOUT 600)

# Every tutorial copied out of the tree runs its own Allrun with only the installed package on
# the paths (tutorialCopy.install installs the build tree once for all of them).
add_test(NAME tutorialCopy.install
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/regression/tutorialCopy.sh install
          ${PROJECT_BINARY_DIR} ${TFSPH_TEST_SCRATCH}/tutorialCopy/prefix)
set_tests_properties(tutorialCopy.install PROPERTIES LABELS regression
  FIXTURES_SETUP tutorialCopyPrefix)
foreach(tutorial damBreak2D damBreak3D hydrostaticTank2D poiseuille2D granularCollapse2D
        cohesiveCut2D saturatedColumn2D submergedCollapse2D wallJetScour2D impingingJet2D
        impingingJet3D pluginEOS pluginDrag)
  add_test(NAME tutorialCopy.${tutorial}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/regression/tutorialCopy.sh run
            ${TFSPH_TEST_SCRATCH}/tutorialCopy/prefix ${PROJECT_SOURCE_DIR}/tutorials/${tutorial}
            ${TFSPH_TEST_SCRATCH}/tutorialCopy/${tutorial})
  set_tests_properties(tutorialCopy.${tutorial} PROPERTIES LABELS regression TIMEOUT 600
    FIXTURES_REQUIRED tutorialCopyPrefix)
endforeach()

# The output opened by Debian 12's ParaView client (label paraview; ./Alltest --paraview, which
# sets TFSPH_PARAVIEW=1: without it these tests report themselves skipped). The first run makes
# the cached Debian root with ParaView (debootstrap, several minutes; tests/paraview).
set(TFSPH_PARAVIEW_TUTORIALS damBreak2D damBreak3D hydrostaticTank2D poiseuille2D
    granularCollapse2D cohesiveCut2D saturatedColumn2D submergedCollapse2D wallJetScour2D
    impingingJet2D impingingJet3D pluginEOS)
add_test(NAME paraview.binary
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/paraview/paraviewTest.sh $<TARGET_FILE:tfsphSolver>
          ${PROJECT_SOURCE_DIR} ${TFSPH_TEST_SCRATCH}/paraview/binary binary readable
          ${TFSPH_PARAVIEW_TUTORIALS})
# The appended form (vtkFormat: appended) that Debian's ParaView cannot read: the reason for the
# default; this test fails when that stops being true.
add_test(NAME paraview.appended
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/paraview/paraviewTest.sh $<TARGET_FILE:tfsphSolver>
          ${PROJECT_SOURCE_DIR} ${TFSPH_TEST_SCRATCH}/paraview/appended appended unreadable
          damBreak2D)
set_tests_properties(paraview.binary paraview.appended PROPERTIES LABELS paraview
  SKIP_RETURN_CODE 77 RESOURCE_LOCK paraviewRoot TIMEOUT 1800)
