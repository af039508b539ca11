// BLAS threads per rank: one when the ranks already fill the node's cores.
//
// Why: OpenBLAS starts as many threads as the node has cores in every process that loads
// it. With R ranks on a node of C cores, each rank's dgemm then runs C threads on the one
// core mpiexec bound it to (or R x C threads on C cores unbound): oversubscription that
// makes ScaLAPACK's LU several times slower than with one thread per rank. The cluster
// guide tells users to set OPENBLAS_NUM_THREADS; this is the default when they do not.
//
// Rule (blas_threads_for): an explicit OPENBLAS_NUM_THREADS or GOTO_NUM_THREADS always wins
// (OMP_NUM_THREADS does not count: it sizes the kernels' OpenMP teams, and the pthreads
// OpenBLAS of Debian ignores it); otherwise, if ranks on this node x OpenMP threads per
// rank >= cores of the node, BLAS gets 1 thread; otherwise it is left as OpenBLAS chose.
#pragma once
#include <string>

#include "flexstab/parallel/communicator.hpp"

namespace flexstab::parallel {

/// What apply_blas_thread_policy saw and did.
struct BlasThreadPolicy {
  int ranks_on_node = 1;   ///< ranks of the communicator sharing this rank's node
  int omp_threads = 1;     ///< omp_get_max_threads() of this rank
  int cores = 1;           ///< logical CPUs of the node (online processors)
  int blas_before = -1;    ///< openblas_get_num_threads() before; -1 without OpenBLAS
  int blas_after = -1;     ///< the same after
  bool changed = false;    ///< openblas_set_num_threads was called
  std::string reason;      ///< one line, for a log
};

/// The pure rule: the BLAS thread count to set, or 0 for "leave it". user_set: the user
/// named the BLAS thread count in the environment.
int blas_threads_for(int ranks_on_node, int omp_threads, int cores, bool user_set);

/// Collective over `comm` (MPI_Comm_split_type(MPI_COMM_TYPE_SHARED) to count the ranks on
/// each node). Applies the rule through openblas_set_num_threads when OpenBLAS is linked
/// (a weak symbol: with another BLAS it does nothing and says so). Call once, after the
/// MpiSession and before the first BLAS call; drivers/main.cpp is the place.
BlasThreadPolicy apply_blas_thread_policy(const Communicator& comm);

/// Eigen's own matrix products run on one thread. Why: they are the small products of the
/// structural space and of the force model (hundreds of columns), called many times per
/// condition; Eigen's OpenMP team costs more than it gives there, and on a busy node its
/// threads spin (measured: the flexible transport run 4 s serial against 26 s with 2 OpenMP
/// threads on a loaded 2-core machine). The large dense work goes through ScaLAPACK/BLAS
/// and the influence kernels keep their own OpenMP loops.
void apply_eigen_thread_policy();

}  // namespace flexstab::parallel
