// GoogleTest main for the MPI tests: one MPI session around the whole run, results
// printed by rank 0 only (other ranks' failures still show: gtest prints them with the
// failing rank's output, see below), and every rank exits with the worst outcome.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>
#include <vector>

#include "flexstab/parallel/communicator.hpp"
#include "flexstab/parallel/thread_policy.hpp"

extern char** environ;

namespace {
std::set<std::string> environment_names() {
  std::set<std::string> out;
  for (char** e = environ; *e; ++e) {
    const std::string kv(*e);
    out.insert(kv.substr(0, kv.find('=')));
  }
  return out;
}
}  // namespace

int main(int argc, char** argv) {
  const std::set<std::string> before = environment_names();
  flexstab::parallel::MpiSession session(&argc, &argv);
  // A test that starts the flexstab executable (std::system) must not hand it the variables
  // MPI_Init set for this process (Open MPI's singleton: PMIX_RANK, PMIX_SERVER_URI*,
  // OMPI_MCA_ess=singleton, ...): with them the child joins this process' PMIx session as a
  // second rank 0 instead of starting its own (under ASan its leak check then dies at exit).
  // They are only read by MPI_Init, so they are removed once it has run.
  std::vector<std::string> added;
  for (const auto& name : environment_names())
    if (!before.count(name)) added.push_back(name);
  for (const auto& name : added) unsetenv(name.c_str());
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
