add_executable(tfsphUnitTests dummy.cpp)
target_link_libraries(tfsphUnitTests PRIVATE tfsph GTest::gtest_main)
