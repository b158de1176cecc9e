#include "approx/sub_mesh.h"

#include <algorithm>
#include <stdexcept>

namespace flowfold {

namespace {

// Whole-mesh face -> sub-mesh face (-1 outside).
std::vector<int> local_faces(int num_faces, const SubMesh& sub) {
  std::vector<int> local(num_faces, -1);
  for (int i = 0; i < static_cast<int>(sub.face.size()); ++i) local[sub.face[i]] = i;
  return local;
}

}  // namespace

Net restrict_net(const Net& net, const SubMesh& sub) {
  const std::vector<int> local = local_faces(net.num_faces(), sub);
  Net out;
  out.scale = net.scale;
  out.method = net.method;
  out.positions = sub.mesh.positions;
  if (!net.positions.empty())
    for (std::size_t i = 0; i < sub.vertex.size(); ++i) out.positions[i] = net.positions[sub.vertex[i]];
  NetPiece piece;
  for (int f : sub.face) {
    const int p = net.parent[f];
    if (p >= 0 && local[p] < 0) throw std::invalid_argument("restrict_net: the faces are not one piece of the net");
    out.parent.push_back(p < 0 ? -1 : local[p]);
    out.corners.push_back(net.corners[f]);
    if (p < 0) {
      if (piece.root >= 0) throw std::invalid_argument("restrict_net: the faces are not one piece of the net");
      piece.root = local[f];
    }
  }
  // Parents before children: the whole net's piece order, restricted.
  for (const NetPiece& whole : net.pieces)
    for (int f : whole.faces)
      if (local[f] >= 0) piece.faces.push_back(local[f]);
  out.pieces.push_back(std::move(piece));
  return out;
}

void merge_piece_net(Net& net, int piece, const SubMesh& sub, const Net& piece_net) {
  if (piece_net.scale != net.scale) throw std::invalid_argument("merge_piece_net: the nets differ in scale");
  if (net.positions.empty()) throw std::invalid_argument("merge_piece_net: the net has no positions");
  for (int i = 0; i < static_cast<int>(sub.face.size()); ++i) {
    const int f = sub.face[i];
    const int p = piece_net.parent[i];
    net.parent[f] = p < 0 ? -1 : sub.face[p];
    net.corners[f] = piece_net.corners[i];
  }
  for (int i = 0; i < static_cast<int>(sub.vertex.size()); ++i) net.positions[sub.vertex[i]] = piece_net.positions[i];
  auto to_whole = [&](const NetPiece& p) {
    NetPiece w;
    w.root = sub.face[p.root];
    for (int f : p.faces) w.faces.push_back(sub.face[f]);
    return w;
  };
  net.pieces[piece] = to_whole(piece_net.pieces.front());
  for (std::size_t k = 1; k < piece_net.pieces.size(); ++k) net.pieces.push_back(to_whole(piece_net.pieces[k]));
}

}  // namespace flowfold
