// GoogleTest main for the MPI tests: one MPI session around the whole run, results
// printed by rank 0 only (other ranks' failures still show: gtest prints them with the
// failing rank's output, see below), and every rank exits with the worst outcome.
#include <gtest/gtest.h>

#include <cstdio>

#include "flexstab/parallel/communicator.hpp"
#include "flexstab/parallel/thread_policy.hpp"

int main(int argc, char** argv) {
  flexstab::parallel::MpiSession session(&argc, &argv);
  flexstab::parallel::apply_eigen_thread_policy();
  ::testing::InitGoogleTest(&argc, argv);
  const auto world = flexstab::parallel::Communicator::world();
  if (world.rank() != 0) {
    // Keep failures visible from every rank, but not the per-test chatter.
    auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
    struct FailurePrinter : ::testing::EmptyTestEventListener {
      int rank;
      explicit FailurePrinter(int r) : rank(r) {}
      void OnTestPartResult(const ::testing::TestPartResult& r) override {
        if (r.failed())
          std::fprintf(stderr, "[rank %d] %s:%d: Failure\n%s\n", rank, r.file_name() ? r.file_name() : "?",
                       r.line_number(), r.summary());
      }
    };
    listeners.Append(new FailurePrinter(world.rank()));
  }
  const int rc = RUN_ALL_TESTS();
  return world.allreduce_max(rc);
}
