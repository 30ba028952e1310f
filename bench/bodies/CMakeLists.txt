# Many-bodies benchmark: built with the project (target many_bodies), never run by ctest.
add_executable(many_bodies many_bodies.cpp ${PROJECT_SOURCE_DIR}/tests/bodies/dem_scene.cpp)
target_include_directories(many_bodies PRIVATE ${PROJECT_SOURCE_DIR}/tests/bodies)
target_link_libraries(many_bodies PRIVATE scree_solver_app)
