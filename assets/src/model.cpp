// Loads the committed glTF models with assimp, walking the intact node hierarchy (no
// aiProcess_PreTransformVertices, docs/rendering-stack.md) and baking each node's global transform into
// its part's positions and normals.
#include "tres/assets/model.hpp"

#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "tres/common/data_dir.hpp"
#include "tres/common/error.hpp"

namespace tres::assets {
namespace {

/// glTF file axes to tres model axes. The generator stores feet in our own right-handed, y-up
/// model axes (assets/README.md), so the one fixed matrix is the identity; it stays here, the
/// single place to change if a file ever came in glTF's own convention (+Z forward, metres).
const Eigen::Affine3d& gltf_to_model() {
  static const Eigen::Affine3d identity = Eigen::Affine3d::Identity();
  return identity;
}

Eigen::Affine3d to_eigen(const aiMatrix4x4& m) {
  // assimp's float matrix, widened explicitly (clang's -Wdouble-promotion).
  Eigen::Matrix4f out;
  out << m.a1, m.a2, m.a3, m.a4,  //
      m.b1, m.b2, m.b3, m.b4,     //
      m.c1, m.c2, m.c3, m.c4,     //
      m.d1, m.d2, m.d3, m.d4;
  return Eigen::Affine3d(out.cast<double>());
}

Eigen::Vector3f material_color(const aiMaterial* material) {
  aiColor4D c(0.7F, 0.7F, 0.7F, 1.0F);
  // assimp 5.2 hands glTF's baseColorFactor over as the diffuse colour (docs/rendering-stack.md); the
  // PBR key is read first where a newer assimp fills it.
  if (material->Get(AI_MATKEY_BASE_COLOR, c) != AI_SUCCESS) {
    material->Get(AI_MATKEY_COLOR_DIFFUSE, c);
  }
  return {c.r, c.g, c.b};
}

struct Walker {
  const aiScene& scene;
  const std::string& file;
  Model& model;

  void walk(const aiNode& node, const Eigen::Affine3d& parent_to_model, const std::string& parent) {
    const Eigen::Affine3d node_to_model = parent_to_model * to_eigen(node.mTransformation);
    const std::string name = node.mName.C_Str();
    if (node.mNumMeshes == 0) {
      model.markers.push_back(Marker{name, parent, node_to_model.translation()});
    } else {
      MeshPart part;
      part.name = name;
      part.parent = parent;
      part.node_to_model = node_to_model;
      // Normals transform with the inverse transpose of the linear part (a no-op for the
      // rotations and translations the generator writes, right for any scale too).
      const Eigen::Matrix3d normal_matrix = node_to_model.linear().inverse().transpose();
      for (unsigned k = 0; k < node.mNumMeshes; ++k) {
        const aiMesh& mesh = *scene.mMeshes[node.mMeshes[k]];
        if ((mesh.mPrimitiveTypes & aiPrimitiveType_TRIANGLE) == 0) continue;  // SortByPType split
        if (!mesh.HasNormals()) {
          throw InputError(file, name, "mesh has no normals (the models carry explicit flat normals)");
        }
        if (k == 0 || part.triangles.empty()) part.base_color = material_color(scene.mMaterials[mesh.mMaterialIndex]);
        const auto base = static_cast<std::uint32_t>(part.positions_ft.size());
        for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
          const aiVector3D& p = mesh.mVertices[v];
          const aiVector3D& n = mesh.mNormals[v];
          part.positions_ft.push_back(node_to_model * Eigen::Vector3f(p.x, p.y, p.z).cast<double>());
          part.normals.push_back((normal_matrix * Eigen::Vector3f(n.x, n.y, n.z).cast<double>()).normalized());
        }
        for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
          const aiFace& face = mesh.mFaces[f];
          if (face.mNumIndices != 3) continue;
          part.triangles.push_back({base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]});
        }
      }
      model.parts.push_back(std::move(part));
    }
    for (unsigned c = 0; c < node.mNumChildren; ++c) walk(*node.mChildren[c], node_to_model, name);
  }
};

}  // namespace

const MeshPart* Model::find(std::string_view part_name) const noexcept {
  for (const MeshPart& p : parts) {
    if (p.name == part_name) return &p;
  }
  return nullptr;
}

const Marker* Model::find_marker(std::string_view marker_name) const noexcept {
  for (const Marker& m : markers) {
    if (m.name == marker_name) return &m;
  }
  return nullptr;
}

Eigen::AlignedBox3d Model::bounds_ft() const {
  Eigen::AlignedBox3d box;  // empty
  for (const MeshPart& p : parts) {
    for (const Eigen::Vector3d& v : p.positions_ft) box.extend(v);
  }
  return box;
}

std::size_t Model::triangle_count() const noexcept {
  std::size_t n = 0;
  for (const MeshPart& p : parts) n += p.triangles.size();
  return n;
}

std::filesystem::path assets_dir() { return data_folder("TRES_ASSETS_DIR", "", "models/"); }

Model load_model(const std::filesystem::path& file) {
  const std::string name = file.string();
  if (!std::filesystem::is_regular_file(file)) throw InputError(name, "", "no such model file");
  Assimp::Importer importer;  // owns the scene: freed with the importer (RAII)
  // Triangulate and sort primitive types so that only triangles reach the parts; joining
  // identical vertices keeps flat shading because flat normals differ from face to face.
  const unsigned flags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_ValidateDataStructure |
                         aiProcess_SortByPType | aiProcess_FindInvalidData;
  const aiScene* scene = importer.ReadFile(name, flags);
  if (scene == nullptr)
    throw InputError(name, "", std::string("assimp could not read it: ") + importer.GetErrorString());
  if ((scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0 || scene->mRootNode == nullptr) {
    throw InputError(name, "", "the model is incomplete (no node tree)");
  }
  Model model;
  model.name = file.stem().string();
  Walker walker{*scene, name, model};
  walker.walk(*scene->mRootNode, gltf_to_model(), "");
  if (model.triangle_count() == 0) throw InputError(name, "", "the model has no triangles");
  for (const MeshPart& p : model.parts) {
    for (const Eigen::Vector3d& v : p.positions_ft) {
      if (!v.allFinite()) throw InputError(name, p.name, "a vertex is not finite");
    }
  }
  return model;
}

Model load_aircraft() { return load_model(assets_dir() / "models" / "aircraft.gltf"); }
Model load_rocket() { return load_model(assets_dir() / "models" / "rocket.gltf"); }
Model load_crewman() { return load_model(assets_dir() / "models" / "crewman.gltf"); }

}  // namespace tres::assets
