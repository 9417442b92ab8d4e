// main() of a multi-rank GoogleTest program: MPI lives for the whole run, only rank 0 prints,
// every rank's failures count in its exit code.
#pragma once

#include <gtest/gtest.h>

#include "common/cluster/mpi_env.hpp"

namespace snakebot::testing {
inline MpiEnvironment* g_mpi = nullptr;
}

#define SNAKEBOT_MPI_TEST_MAIN()                                         \
  int main(int argc, char** argv) {                                      \
    snakebot::MpiEnvironment mpi(&argc, &argv);                          \
    snakebot::testing::g_mpi = &mpi;                                     \
    ::testing::InitGoogleTest(&argc, argv);                              \
    if (mpi.rank() != 0) {                                               \
      auto& listeners = ::testing::UnitTest::GetInstance()->listeners(); \
      delete listeners.Release(listeners.default_result_printer());      \
    }                                                                    \
    return RUN_ALL_TESTS();                                              \
  }
