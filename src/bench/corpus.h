#pragma once
// The corpus filter of the paper's study (§5): keep closed, manifold, single-component, genus-0 models;
// list every other file with the reason.
#include <string>
#include <vector>

#include "bench/run_list.h"
#include "core/progress.h"
#include "mesh/validate.h"

namespace flowfold::bench {

struct RejectedModel {
  std::string name;    ///< path relative to the corpus folder
  std::string reason;  ///< e.g. "genus 1", "2 components", "open: 24 boundary edges", a load error
};

struct CorpusScan {
  std::vector<CorpusModel> accepted;  ///< sorted by name (byte order), so every shard sees the same list
  std::vector<RejectedModel> rejected;
};

/// Why the paper's filter leaves a validated model out, in the order a user would fix it ("open: 24 boundary
/// edges in 1 loops", "2 components", "genus 1", or the reason it cannot be unfolded); empty when it is kept.
/// `any_genus` also keeps a closed one-piece model of higher genus (the Stanford dragon res3, genus 1): Tabu
/// unfolds it, the flows that need genus 0 (cMCF, IIF) then fail with their reason.
std::string corpus_rejection(const MeshReport& report, bool any_genus = false);

/// Every file under `dir` (recursively) with a mesh extension (.obj .stl .ply .off .gltf .glb, any case),
/// loaded with load_mesh and checked by validate_mesh (with its safe repairs), `jobs` files at a time.
/// Never throws for a bad model. \throw InputError when `dir` is not a readable folder.
CorpusScan scan_corpus(const std::string& dir, const ProgressCallback& progress = {}, int jobs = 1,
                       bool any_genus = false);

/// Writes `scan` as CSV (model,faces,status,reason), accepted and rejected rows sorted by name, atomically.
void write_corpus_csv(const std::string& path, const CorpusScan& scan);

}  // namespace flowfold::bench
