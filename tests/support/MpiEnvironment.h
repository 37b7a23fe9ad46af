#pragma once
// MPI_Init before the first test and MPI_Finalize after the last, once per test executable
// however many of its files include this (an inline variable is initialised once), with
// gtest_main's main.
#include <gtest/gtest.h>
#include <mpi.h>

namespace tabletsim::test {

struct MpiEnvironment : ::testing::Environment {
    void SetUp() override {
        int init = 0;
        MPI_Initialized(&init);
        if (!init) MPI_Init(nullptr, nullptr);
    }
    void TearDown() override {
        int done = 0;
        MPI_Finalized(&done);
        if (!done) MPI_Finalize();
    }
};

inline ::testing::Environment* const mpiEnvironment = ::testing::AddGlobalTestEnvironment(new MpiEnvironment);

} // namespace tabletsim::test
