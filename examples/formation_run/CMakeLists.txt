# A small formation run of the runtime alone, printed (the README's main job until the
# simulator arrives).
add_executable(formation_run main.cpp)
target_link_libraries(formation_run PRIVATE cohort::runtime)
cohort_set_warnings(formation_run)
