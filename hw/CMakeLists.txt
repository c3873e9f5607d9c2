# cohort::hw: the hardware drivers (docs/hardware.md). The Nomad 150's serial protocol
# (its codec, the host's side of the line, the Body that drives a base) and the
# Cognachrome vision board's, over a byte stream: a serial port (libserial) or any file
# descriptor (a pty). The drivers never depend on the simulator; the emulators
# (cohort::hw_emulators) use the overlay's scene and the runtime's geometry.
pkg_check_modules(LIBSERIAL REQUIRED IMPORTED_TARGET libserial)

add_library(cohort_hw STATIC
  src/fd_stream.cpp
  src/serial_port_stream.cpp
  src/nomad/protocol.cpp
  src/nomad/packet.cpp
  src/nomad/state.cpp
  src/nomad/request.cpp
  src/nomad/client.cpp
  src/nomad/describe.cpp
  src/nomad/nomad_body.cpp
  src/nomad/nomad_spec.cpp
  src/cognachrome/frame.cpp
  src/cognachrome/calibration.cpp
  src/cognachrome/vision_board.cpp
  src/hummer/register_bus.cpp
  src/hummer/port_io_bus.cpp
  src/hummer/controller.cpp
  src/hummer/brake.cpp
  src/hummer/steer.cpp
  src/hummer/throttle.cpp
  src/hummer/counter.cpp
  src/hummer/speed.cpp
  src/hummer/stream_bus.cpp
  src/hummer/hummer_stack.cpp
  src/hummer/hummer_body.cpp
  src/hummer/hummer_spec.cpp
)
add_library(cohort::hw ALIAS cohort_hw)
target_include_directories(cohort_hw PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(cohort_hw PUBLIC cohort::support cohort::runtime cohort::body PRIVATE PkgConfig::LIBSERIAL)
cohort_set_warnings(cohort_hw)

# What a robot executable links to drive hardware with --hw (registered with the
# runtime as the program starts: runtime/lcm/robot_hardware.hpp). An object library,
# so that its registration is linked whether or not anything names it;
# cohort_add_cnl_executable links it into every robot executable.
add_library(cohort_hw_robot OBJECT src/robot/register_kinds.cpp)
target_link_libraries(cohort_hw_robot PUBLIC cohort::hw cohort::body)
cohort_set_warnings(cohort_hw_robot)

# The emulators' library: a Nomad base and a Cognachrome board that answer their
# protocols from an overlay's scene, on ptys.
add_library(cohort_hw_emulators STATIC
  src/pty.cpp
  src/emulator/world_geometry.cpp
  src/emulator/nomad_base.cpp
  src/emulator/emulated_line.cpp
  src/emulator/cognachrome_board.cpp
  src/emulator/emulator.cpp
  src/emulator/emulated_bus.cpp
  src/emulator/lm629_chip.cpp
  src/emulator/hummer_vehicle.cpp
  src/emulator/bus_server.cpp
)
add_library(cohort::hw_emulators ALIAS cohort_hw_emulators)
target_link_libraries(cohort_hw_emulators PUBLIC cohort::hw cohort::odl util)
cohort_set_warnings(cohort_hw_emulators)

# nomadctl: one command to a base, its State printed (the actuator test program).
add_executable(nomadctl tools/nomadctl_main.cpp)
target_link_libraries(nomadctl PRIVATE cohort::hw cohort::command_line)
cohort_set_warnings(nomadctl)

# nomad-emulator: bases on ptys in an overlay's scene.
add_executable(nomad-emulator tools/nomad_emulator_main.cpp)
target_link_libraries(nomad-emulator PRIVATE cohort::hw_emulators cohort::command_line)
cohort_set_warnings(nomad-emulator)

# hummer-emulator: Hummers' stacks and vehicles, each stack's register bus on a pty.
add_executable(hummer-emulator tools/hummer_emulator_main.cpp)
target_link_libraries(hummer-emulator PRIVATE cohort::hw_emulators cohort::command_line)
cohort_set_warnings(hummer-emulator)

# hummerctl: one command to a Hummer's stack, its state printed (the actuator test program).
add_executable(hummerctl tools/hummerctl_main.cpp)
target_link_libraries(hummerctl PRIVATE cohort::hw_emulators cohort::command_line)
cohort_set_warnings(hummerctl)

# hummer-experiment: the report's section 3.2 experiments on an emulated Hummer, plotted.
add_executable(hummer-experiment tools/hummer_experiment_main.cpp)
target_link_libraries(hummer-experiment PRIVATE cohort::hw_emulators cohort::command_line PkgConfig::CAIRO)
cohort_set_warnings(hummer-experiment)
