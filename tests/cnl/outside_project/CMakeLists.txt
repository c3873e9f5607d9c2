# An outside project that uses an installed Cohort: find_package(Cohort), then one
# line turns a CNL network, or a CDL configuration, into a robot executable.
cmake_minimum_required(VERSION 3.25)
project(CohortOutsideProject LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(Cohort 0.1 REQUIRED)
cohort_add_cnl_executable(wanderer wanderer.cnl)
cohort_add_robot(courier CONFIG courier.cdl)
