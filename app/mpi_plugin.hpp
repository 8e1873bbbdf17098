// quadtwist CLI — the MPI plugin's interface
// (docs/campaigns.md#mpi-many-processes-one-machine-or-a-cluster).
//
// Only `campaign` under a launcher (mpirun, srun) uses MPI, so MPI and its libraries are not
// linked into the `quadtwist` binary: they live in the module `quadtwist-mpi.so`, which
// app/mpi_ranks.cpp opens at run time (dlopen) when a launcher started the process. Every other
// command starts without loading them (docs/performance.md#start-up). The module exports one C
// symbol, `quadtwist_mpi_plugin`, returning this table of plain C functions over MPI_COMM_WORLD.
#pragma once

extern "C" {

/// Bumped whenever a field changes; the CLI refuses a module of another version.
#define QUADTWIST_MPI_PLUGIN_VERSION 1

struct QuadtwistMpiPlugin {
  int version;  ///< QUADTWIST_MPI_PLUGIN_VERSION of the module
  /// MPI_Init_thread(MPI_THREAD_FUNNELED), then the world's size and this process's rank.
  /// Returns 0, or MPI's error code.
  int (*init)(int* size, int* rank);
  void (*finalize)();
  void (*barrier)();
  /// MPI_Allreduce of `mine` with MPI_MAX: 1 when any rank passed non-zero.
  int (*any)(int mine);
  /// MPI_Gather of one int to rank 0 (`all`: `size` ints on rank 0, unused elsewhere).
  void (*gather_int)(int mine, int* all);
  /// MPI_Gatherv of `len` bytes to rank 0 at the offsets `offs` (rank 0's `lens`, `offs`, `all`).
  void (*gather_bytes)(const char* mine, int len, char* all, const int* lens, const int* offs);
};

/// The module's one exported symbol.
typedef const QuadtwistMpiPlugin* (*QuadtwistMpiPluginEntry)();
}
