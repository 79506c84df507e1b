// `zoomorph`: the command line of the Zoomorph engine. Every failure ends in a one-line
// message naming the file and the problem, and a documented exit code — never a signal.
#include "Commands.h"

#include "core/Error.h"

#include <cstring>
#include <iostream>
#include <new>

namespace {

const char* kHelp = R"(zoomorph — computational zoomorphic design (after Duncan et al., SIGGRAPH 2015)

usage: zoomorph COMMAND [ARGS...]

commands:
  design --base SHAPE --animal SHAPE -o RESULT.ply [--render P.png] [--report R.json] [--export-parts DIR]
         [--weights TERM=W,...] [--seed N] [--voxel SIZE] [--generations N] [--remove-base-segment ID]
         [--start PHI.json] [--search-nodes N] [--search-seconds S] [--search-descents N] [--smooth] [--no-auto-remove] [--keep-voids]
         [--terms +stability] [--param TERM.NAME=VALUE] [--pose PHI.json]
         [--correspondence ANIMAL=BASE,...] [--placements-compete] [--limb-alignment off|on|best] [--animal-scale-range MIN,MAX]
        the main job: search, refinement, removals and volumetric merge, end to end
  search --base SHAPE --animal SHAPE -o PHI.json [--report R.json] [--weights TERM=W,...] [--search-nodes N]
        the correspondence tree search (Section 7.1): the best configuration and its correspondence
  refine --base SHAPE --animal SHAPE --configuration PHI.json -o REFINED.json [--report R.json] [--seed N]
        CMA-ES refinement (Section 7.2) from a configuration, e.g. one whose pose you edited or pinned
  annotate MESH [-o DIR] [--role base|animal] [--category C] [--up AXIS] [--json] ...
        automatic segmentation, skeleton, skinning weights and upright suggestion for an imported mesh
  info SHAPE [--seg FILE] [--annotations FILE] [--json]
        mesh and annotation summary with validation (open, non-manifold, components ...)
  convert IN OUT [--seg FILE] [--up AXIS] [--rotate AXIS:DEG] [--ascii] [--mesh-only]
        convert between OFF, OBJ, PLY, STL (glTF/GLB import); sidecars are written beside OUT
  reorient SHAPE --up AXIS | --rotate AXIS:DEG [-o OUT]
        make a shape upright: --up names its current up axis (+z, -x, ...), which becomes +y
  library list [--json]
        the embedded default library (procedurally generated, fully annotated)
  library export DIR [--format ply|obj|stl|off] [--only NAME,...] [--render]
        write the default library (meshes, .seg, .shape.json, skeletons) and pictures
  library index DIR [--json]
        index a folder of shapes (SQLite: graphs, thumbnails, kernel scores; only changes re-indexed)
  rank --library DIR [--base NAME | --animal NAME] [--top K] [--json]
        base/animal pairs ranked by the graph walk kernel (Section 5.1)
  batch (--library DIR [--top K] | --pairs FILE) -o OUT [--jobs N] [--threads T] [--mpi] [-- DESIGN OPTIONS...]
        many designs: mesh, report and picture per pair in OUT/BASE+ANIMAL/, manifest OUT/batch.json
        and batch.csv, gallery OUT/index.html; resumable; under mpirun with --mpi (docs/batch.md)
  render SHAPE -o PICTURE.png [--view three-quarter|front|side|top] [--size WxH] [--colour segments|labels|salience|plain]
        picture of a shape rendered without a display
  energy --base SHAPE --animal SHAPE [--config PHI.json] [--weights TERM=W,...] [--terms LIST] [--param TERM.NAME=VALUE] [--json]
        every term of the configuration energy E(phi, w) (Eq. 2) for a configuration
  zone --base SHAPE --points FILE [--json]
        the zone r(p) of Eq. (1) for each point of FILE (1 free, -1 restricted)
  plugins [--json] [--path DIR]
        plugins found on the search paths and their status (loaded, refused, failed, disabled)

--terms LIST chooses the energy terms of design, search, refine and energy: "a,b" exactly
these, "+id" / "-id" the defaults (the paper's five, attachment, coincidence and standing)
with / without a term, e.g. --terms +stability for the example plugin (see `zoomorph plugins`).
--param TERM.NAME=VALUE (repeatable) sets a parameter a term declares, e.g. --param coincidence.reach=0.05;
`zoomorph plugins` lists every term's parameters with their ranges.

SHAPE is a mesh file (its NAME.seg / NAME_0.seg and NAME.shape.json are read when
present) or the name of a default-library shape (see `zoomorph library list`).

options: --help, --version
exit codes: 0 success; 1 malformed or inconsistent input file; 2 bad command line or
impossible parameter; 3 file could not be read or written; 4 internal error; 130 interrupted.
)";

int dispatch(const std::string& command, const zm::cli::Args& rest) {
    using namespace zm::cli;
    if (command == "info") return runInfo(rest);
    if (command == "convert") return runConvert(rest);
    if (command == "reorient") return runReorient(rest);
    if (command == "library") return runLibrary(rest);
    if (command == "render") return runRender(rest);
    if (command == "plugins") return runPlugins(rest);
    if (command == "energy") return runEnergy(rest);
    if (command == "zone") return runZone(rest);
    if (command == "design") return runDesign(rest);
    if (command == "rank") return runRank(rest);
    if (command == "search") return runSearch(rest);
    if (command == "refine") return runRefine(rest);
    if (command == "annotate") return runAnnotate(rest);
    if (command == "batch") return runBatch(rest);
    throw zm::UsageError("", "unknown command '" + command + "' (see zoomorph --help)");
}

}  // namespace

int main(int argc, char** argv) {
    using namespace zm::cli;
    std::ios::sync_with_stdio(false);
    if (argc < 2) {
        std::cerr << kHelp;
        return kExitUsageError;
    }
    const std::string command = argv[1];
    if (command == "--help" || command == "-h" || command == "help") {
        std::cout << kHelp;
        return kExitOk;
    }
    if (command == "--version") {
        std::cout << "zoomorph " << ZM_VERSION << "\n";
        return kExitOk;
    }
    Args rest(argv + 2, argv + argc);
    try {
        return dispatch(command, rest);
    } catch (const zm::CancelledError&) {
        std::cerr << "zoomorph " << command << ": cancelled; nothing was written\n";
        return kExitInterrupted;
    } catch (const zm::UsageError& e) {
        std::cerr << "zoomorph " << command << ": " << e.what() << "\n";
        return kExitUsageError;
    } catch (const zm::IoError& e) {
        std::cerr << "zoomorph " << command << ": " << e.what() << "\n";
        return kExitIoError;
    } catch (const zm::Error& e) {
        std::cerr << "zoomorph " << command << ": " << e.what() << "\n";
        return kExitInputError;
    } catch (const std::bad_alloc&) {
        std::cerr << "zoomorph " << command << ": out of memory\n";
        return kExitInternal;
    } catch (const std::exception& e) {
        std::cerr << "zoomorph " << command << ": internal error: " << e.what() << "\n";
        return kExitInternal;
    }
}
