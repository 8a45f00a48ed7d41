// Mesh files through assimp: triangulated, normals generated where the file has none,
// vertices of every sub-mesh merged into one, scaled to metres as the URDF asks.
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <fmt/format.h>

#include "neuroloop/world/robot_model.hpp"
#include "neuroloop/core/input_file.hpp"

namespace neuroloop::world {

namespace {
void append(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, const Eigen::Vector3d& scale, triangle_mesh& out) {
    const aiMatrix4x4 to_root = parent * node.mTransformation;
    aiMatrix3x3 normal_matrix(to_root);
    normal_matrix.Inverse().Transpose();
    for (unsigned k = 0; k < node.mNumMeshes; ++k) {
        const aiMesh& m = *scene.mMeshes[node.mMeshes[k]];
        const auto base = static_cast<std::uint32_t>(out.positions.size());
        for (unsigned v = 0; v < m.mNumVertices; ++v) {
            const aiVector3D p = to_root * m.mVertices[v];
            out.positions.emplace_back(static_cast<float>(p.x * scale.x()), static_cast<float>(p.y * scale.y()), static_cast<float>(p.z * scale.z()));
            aiVector3D n = m.HasNormals() ? normal_matrix * m.mNormals[v] : aiVector3D(0, 0, 1);
            n.Normalize();
            out.normals.emplace_back(n.x, n.y, n.z);
        }
        for (unsigned f = 0; f < m.mNumFaces; ++f)
            if (m.mFaces[f].mNumIndices == 3)
                out.triangles.push_back({base + m.mFaces[f].mIndices[0], base + m.mFaces[f].mIndices[1], base + m.mFaces[f].mIndices[2]});
    }
    for (unsigned c = 0; c < node.mNumChildren; ++c) append(scene, *node.mChildren[c], to_root, scale, out);
}
}  // namespace

std::shared_ptr<const triangle_mesh> load_mesh(const std::string& file, const Eigen::Vector3d& scale, const core::source_loc& loc) {
    core::require_regular_file(file, loc, "mesh");
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(file, aiProcess_Triangulate | aiProcess_GenSmoothNormals | aiProcess_JoinIdenticalVertices);
    if (!scene || !scene->mRootNode)
        throw core::input_error(loc, fmt::format("mesh '{}' could not be read: {}", file, importer.GetErrorString()), "an OBJ, STL or DAE file");
    auto out = std::make_shared<triangle_mesh>();
    out->file = file;
    append(*scene, *scene->mRootNode, aiMatrix4x4(), scale, *out);
    if (out->triangles.empty()) throw core::input_error(loc, fmt::format("mesh '{}' has no triangles", file), "a mesh with faces");
    return out;
}

}  // namespace neuroloop::world
