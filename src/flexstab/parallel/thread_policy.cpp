#include "flexstab/parallel/thread_policy.hpp"

#include <Eigen/Core>

#include <omp.h>
#include <unistd.h>

#include <cstdlib>

// OpenBLAS's thread controls, weak: absent (null) when another BLAS is linked.
extern "C" {
void openblas_set_num_threads(int n) __attribute__((weak));
int openblas_get_num_threads(void) __attribute__((weak));
}

namespace flexstab::parallel {

int blas_threads_for(int ranks_on_node, int omp_threads, int cores, bool user_set) {
  if (user_set) return 0;
  if (static_cast<long long>(ranks_on_node) * omp_threads >= cores) return 1;
  return 0;
}

BlasThreadPolicy apply_blas_thread_policy(const Communicator& comm) {
  BlasThreadPolicy p;
  const Communicator node = comm.split_shared();
  p.ranks_on_node = node.size();
  p.omp_threads = omp_get_max_threads();
  const long online = sysconf(_SC_NPROCESSORS_ONLN);
  p.cores = online > 0 ? static_cast<int>(online) : 1;
  const bool have_openblas = openblas_set_num_threads != nullptr && openblas_get_num_threads != nullptr;
  p.blas_before = have_openblas ? openblas_get_num_threads() : -1;
  p.blas_after = p.blas_before;
  const bool user_set = std::getenv("OPENBLAS_NUM_THREADS") != nullptr || std::getenv("GOTO_NUM_THREADS") != nullptr;
  const int want = blas_threads_for(p.ranks_on_node, p.omp_threads, p.cores, user_set);
  if (user_set) {
    p.reason = "OPENBLAS_NUM_THREADS or GOTO_NUM_THREADS is set: BLAS threads left as set";
  } else if (want == 0) {
    p.reason = "ranks on the node x OpenMP threads < cores: BLAS threads left as OpenBLAS chose";
  } else if (!have_openblas) {
    p.reason = "the ranks fill the cores, but the linked BLAS is not OpenBLAS: nothing set";
  } else {
    openblas_set_num_threads(want);
    p.blas_after = openblas_get_num_threads();
    p.changed = true;
    p.reason = "ranks on the node x OpenMP threads >= cores: 1 BLAS thread per rank";
  }
  return p;
}

void apply_eigen_thread_policy() { Eigen::setNbThreads(1); }

}  // namespace flexstab::parallel
