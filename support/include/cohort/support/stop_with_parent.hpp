#pragma once
/// A process started for a run (a robot executable, an emulator) ends with the process
/// that started it, even when that one is killed outright (SIGKILL) and cannot stop it.
/// The starter puts its pid in the child's environment under kParentPidVariable; the
/// child calls stop_with_parent once its signal handlers are in place.

namespace cohort::support {

/// The environment variable a starter sets to its own pid.
inline constexpr const char* kParentPidVariable = "COHORT_PARENT_PID";

/// When kParentPidVariable names a pid, asks the kernel to send this process `signal`
/// when its parent dies (Linux's PR_SET_PDEATHSIG), and raises `signal` at once if
/// the parent named is already gone. True when it was armed; false without the
/// variable (a process started by hand lives on its own) or on a non-Linux system.
bool stop_with_parent(int signal);

}  // namespace cohort::support
