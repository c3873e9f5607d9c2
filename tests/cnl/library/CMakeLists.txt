# The behavior library (cnl/lib) compiled into test networks, each stepped on
# hand-built perceptions against direct calls of the runtime it wires.
cohort_add_cnl_executable(cnl_lib_ugv_network ugv_network.cnl)
cohort_add_cnl_executable(cnl_lib_aura_network aura_network.cnl)
cohort_add_cnl_executable(cnl_lib_fsa_network fsa_network.cnl)
cohort_add_cnl_executable(cnl_lib_fsa_invalid_network fsa_invalid_network.cnl)
# The robot executables are not needed by the tests: out of the default build.
set_target_properties(cnl_lib_ugv_network cnl_lib_aura_network cnl_lib_fsa_network cnl_lib_fsa_invalid_network
                      PROPERTIES EXCLUDE_FROM_ALL TRUE)

cohort_add_test(cnl_library_tests
                SOURCES ugv_library_test.cpp aura_library_test.cpp fsa_library_test.cpp
                LIBS cnl_lib_ugv_network_controller cnl_lib_aura_network_controller cnl_lib_fsa_network_controller
                     cnl_lib_fsa_invalid_network_controller)
