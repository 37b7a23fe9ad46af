#pragma once
// MPI_Init before the first test and MPI_Finalize after the last, once per test executable
// however many of its files include this (an inline variable is initialised once), with
// gtest_main's main.
#include <gtest/gtest.h>
#include <mpi.h>
#include <stdlib.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>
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
        if (!init) {
            // ctest -j starts test processes side by side, each an MPI singleton; two creating
            // Open MPI's shared session directory (/tmp/ompi.<host>.<uid>) at once made one fail
            // MPI_Init ("File exists", seen on a fresh machine). Each singleton gets its own (a
            // rank mpirun started uses its daemon's).
            const bool singleton = !std::getenv("OMPI_COMM_WORLD_SIZE") && !std::getenv("PMIX_RANK");
            if (singleton && !std::getenv("OMPI_MCA_orte_tmpdir_base")) {
                const char* tmp = std::getenv("TMPDIR");
                std::string base = std::string(tmp && *tmp ? tmp : "/tmp") + "/tabletsim-mpi-XXXXXX";
                if (mkdtemp(base.data())) {
                    sessionDir_ = base;
                    setenv("OMPI_MCA_orte_tmpdir_base", base.c_str(), 1);
                }
            }
            MPI_Init(nullptr, nullptr);
        }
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
        if (!sessionDir_.empty()) {
            std::error_code ignored;
            std::filesystem::remove_all(sessionDir_, ignored);
        }
    }

private:
    std::string sessionDir_;
};

inline ::testing::Environment* const mpiEnvironment = ::testing::AddGlobalTestEnvironment(new MpiEnvironment);

} // namespace tabletsim::test
