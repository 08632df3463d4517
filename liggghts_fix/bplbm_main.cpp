// The bplbm executable: Debian's LIGGGHTS 3.8 with bplbm's styles registered.
//
// main() is upstream LIGGGHTS's main (same signal handling, same command-line flags, parsed by
// the LAMMPS constructor); the only additions are the style registration and the `-h` list.
#include <dlfcn.h>
#include <mpi.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "input.h"
#include "lammps.h"
#include "signal_handling.h"
#include "style_registry.h"
#include "universe.h"

// Both the LAMMPS constructor and Input::clear() (the `clear` command) rebuild Modify and Force
// and then call LAMMPS::post_create() through the PLT. Defining it here interposes the library's
// copy: we forward to it and register our styles, so they survive `clear`.
void LAMMPS_NS::LAMMPS::post_create() {
  using PostCreate = void (*)(LAMMPS*);
  static const auto library_post_create =
      reinterpret_cast<PostCreate>(dlsym(RTLD_NEXT, "_ZN9LAMMPS_NS6LAMMPS11post_createEv"));
  if (!library_post_create) {
    std::fprintf(stderr, "bplbm: cannot find LAMMPS::post_create in libliggghts: %s\n", dlerror());
    std::abort();
  }
  library_post_create(this);
  bplbm::register_styles(this);
}

namespace {

bool asks_for_help(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (!std::strcmp(argv[i], "-h") || !std::strcmp(argv[i], "-help")) return true;
  return false;
}

int world_rank = 0;

// LIGGGHTS prints its help from inside the LAMMPS constructor and exits there (after
// MPI_Finalize); our list follows from an exit handler.
void print_bplbm_styles_at_exit() {
  if (world_rank == 0) bplbm::print_styles(stdout);
  std::fflush(stdout);
}

// LIGGGHTS-PUBLIC 3.8's error functions (Error::all, one, fix_error, ...) add, one time in five,
// a "comment from the off" that they read from a destroyed string (SpecialMessages::
// generate_message in error_special.h returns the c_str() of a local std::string): a line of
// garbage after the ERROR, from freed memory. They do so only where the version string contains
// "PUBLIC"; after the banner, bplbm's says "Public" instead. (read_restart of a file that
// Debian's liggghts wrote then warns that the versions differ; nothing else reads the string.)
void hide_public_version(LAMMPS_NS::Universe* universe) {
  // In place: the Universe owns the buffer (new[] / delete[]).
  for (char* at = std::strstr(universe->version, "PUBLIC"); at; at = std::strstr(at, "PUBLIC"))
    std::memcpy(at, "Public", 6);
}

}  // namespace

int main(int argc, char** argv) {
  // error->one() calls MPI_Abort: keep screen output line-buffered so it is not lost.
  std::setvbuf(stdout, nullptr, _IOLBF, 0);

  struct sigaction int_action = {};
  struct sigaction usr1_action = {};
  int_action.sa_handler = LAMMPS_NS::SignalHandler::int_handler;
  sigaction(SIGINT, &int_action, nullptr);
  sigaction(SIGTERM, &int_action, nullptr);
  usr1_action.sa_handler = LAMMPS_NS::SignalHandler::usr1_handler;
  sigaction(SIGUSR1, &usr1_action, nullptr);

  MPI_Init(&argc, &argv);
  MPI_Comm_rank(MPI_COMM_WORLD, &world_rank);
  if (asks_for_help(argc, argv)) std::atexit(print_bplbm_styles_at_exit);

  auto* lammps = new LAMMPS_NS::LAMMPS(argc, argv, MPI_COMM_WORLD);
  hide_public_version(lammps->universe);
  lammps->input->file();
  delete lammps;

  MPI_Barrier(MPI_COMM_WORLD);
  MPI_Finalize();
  return 0;
}
