// quadtwist — the MPI plugin module `quadtwist-mpi.so` (app/mpi_plugin.hpp): MPI's C API behind a
// table of C functions, opened by the CLI only under a launcher (docs/campaigns.md).
#include "mpi_plugin.hpp"

#include <mpi.h>

namespace {

int init(int* size, int* rank) {
  int provided = 0;
  const int rc = MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  if (rc != MPI_SUCCESS) return rc;
  MPI_Comm_size(MPI_COMM_WORLD, size);
  MPI_Comm_rank(MPI_COMM_WORLD, rank);
  return 0;
}

void finalize() { MPI_Finalize(); }

void barrier() { MPI_Barrier(MPI_COMM_WORLD); }

int any(int mine) {
  int out = 0;
  MPI_Allreduce(&mine, &out, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  return out;
}

void gather_int(int mine, int* all) {
  MPI_Gather(&mine, 1, MPI_INT, all, 1, MPI_INT, 0, MPI_COMM_WORLD);
}

void gather_bytes(const char* mine, int len, char* all, const int* lens, const int* offs) {
  MPI_Gatherv(mine, len, MPI_CHAR, all, lens, offs, MPI_CHAR, 0, MPI_COMM_WORLD);
}

constexpr QuadtwistMpiPlugin kPlugin{
    QUADTWIST_MPI_PLUGIN_VERSION, init, finalize, barrier, any, gather_int, gather_bytes};

}  // namespace

extern "C" __attribute__((visibility("default"))) const QuadtwistMpiPlugin* quadtwist_mpi_plugin() {
  return &kPlugin;
}
