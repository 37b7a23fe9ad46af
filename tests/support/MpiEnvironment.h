#pragma once
// MPI_Init before the first test and MPI_Finalize after the last, once per test executable
// however many of its files include this (an inline variable is initialised once), with
// gtest_main's main.
#include <gtest/gtest.h>
#include <mpi.h>
#if defined(__SANITIZE_ADDRESS__)
#include <sanitizer/lsan_interface.h>
#endif

namespace tabletsim::test {

struct MpiEnvironment : ::testing::Environment {
    void SetUp() override {
        int init = 0;
        MPI_Initialized(&init);
#if defined(__SANITIZE_ADDRESS__)
        // What Open MPI allocates in MPI_Init is its own; some of it in plugins it unloads
        // again at once, which no suppression can name (tests/sanitize.supp).
        const __lsan::ScopedDisabler openMpisOwn;
#endif
        if (!init) MPI_Init(nullptr, nullptr);
    }
    void TearDown() override {
#if defined(__SANITIZE_ADDRESS__)
        // Leaks are checked now, in place of the check at exit: MPI_Finalize unloads Open MPI's
        // plugins, and what they leak by design would then come from unknown modules.
        __lsan_do_leak_check();
#endif
        int done = 0;
        MPI_Finalized(&done);
        if (!done) MPI_Finalize();
    }
};

inline ::testing::Environment* const mpiEnvironment = ::testing::AddGlobalTestEnvironment(new MpiEnvironment);

} // namespace tabletsim::test
