// Mesh files through assimp: triangulated, normals generated where the file has none,
// vertices of every sub-mesh merged into one, in metres and scaled as the model file asks.
// A Collada file's vertices are taken in its own axes with its <unit> applied, whatever its
// <up_axis> says: Gazebo (classic and gz-common), RViz 1 and RViz 2 all read Collada so, and
// the robots written for them are drawn right only so. assimp by default turns a Z_UP file Y-up.
#include <algorithm>

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <fmt/format.h>

#include "neuroloop/world/robot_model.hpp"
#include "neuroloop/core/input_file.hpp"

namespace neuroloop::world {

namespace {

void append(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, const Eigen::Vector3d& scale, triangle_mesh& out, std::vector<std::size_t>& faces_per_material) {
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
        if (m.mMaterialIndex < faces_per_material.size()) faces_per_material[m.mMaterialIndex] += m.mNumFaces;
    }
    for (unsigned c = 0; c < node.mNumChildren; ++c) append(scene, *node.mChildren[c], to_root, scale, out, faces_per_material);
}

// the diffuse colour of the material most of the mesh's faces use, if the file gives one
std::optional<std::array<float, 4>> main_colour(const aiScene& scene, const std::vector<std::size_t>& faces_per_material) {
    if (faces_per_material.empty()) return std::nullopt;
    const auto most = static_cast<unsigned>(std::max_element(faces_per_material.begin(), faces_per_material.end()) - faces_per_material.begin());
    aiColor4D c;
    if (scene.mMaterials[most]->Get(AI_MATKEY_COLOR_DIFFUSE, c) != AI_SUCCESS) return std::nullopt;
    return std::array<float, 4>{c.r, c.g, c.b, c.a};
}

}  // namespace

std::shared_ptr<const triangle_mesh> load_mesh(const std::string& file, const Eigen::Vector3d& scale, const core::source_loc& loc) {
    core::require_regular_file(file, loc, "mesh");
    Assimp::Importer importer;
    importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
    const aiScene* scene = importer.ReadFile(file, aiProcess_Triangulate | aiProcess_GenSmoothNormals | aiProcess_JoinIdenticalVertices);
    if (!scene || !scene->mRootNode)
        throw core::input_error(loc, fmt::format("mesh '{}' could not be read: {}", file, importer.GetErrorString()), "an OBJ, STL or DAE file");
    auto out = std::make_shared<triangle_mesh>();
    out->file = file;
    std::vector<std::size_t> faces_per_material(scene->mNumMaterials, 0);
    append(*scene, *scene->mRootNode, aiMatrix4x4(), scale, *out, faces_per_material);
    if (out->triangles.empty()) throw core::input_error(loc, fmt::format("mesh '{}' has no triangles", file), "a mesh with faces");
    out->rgba = main_colour(*scene, faces_per_material);
    return out;
}

}  // namespace neuroloop::world
