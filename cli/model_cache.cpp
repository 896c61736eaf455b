#include "model_cache.hpp"

#include <elf.h>
#include <link.h>

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "tres/common/atomic_file.hpp"
#include "tres/common/byte_io.hpp"
#include "tres/common/hash.hpp"
#include "tres/common/verify.hpp"

namespace tres::cli {
namespace {

namespace fs = std::filesystem;
constexpr std::string_view kMagic = "tres model cache 4\n";  // 4: the judged surfaces, then the model

/// XXH3-64 of `bytes` (tres::xxh3_hex, as run directories use): the checksum of a copy and the
/// key of the glTF it was made from. FNV-1a, one byte at a time, cost 4 M instructions per run
/// over the 320 KB glTF and the 390 KB copy; XXH3 a few percent of that.
std::uint64_t checksum(std::string_view bytes) {
  const std::string hex = tres::xxh3_hex(bytes);
  std::uint64_t v = 0;
  std::from_chars(hex.data(), hex.data() + hex.size(), v, 16);
  return v;
}

/// The executable's GNU build ID as hex, or "" when it has none.
std::string build_id() {
  std::string id;
  dl_iterate_phdr(
      [](dl_phdr_info* info, std::size_t, void* out) -> int {
        // The first object reported is the executable itself.
        for (int i = 0; i < info->dlpi_phnum; ++i) {
          const ElfW(Phdr)& ph = info->dlpi_phdr[i];
          if (ph.p_type != PT_NOTE) continue;
          const auto* p = reinterpret_cast<const unsigned char*>(info->dlpi_addr + ph.p_vaddr);
          const unsigned char* end = p + ph.p_memsz;
          while (p + sizeof(ElfW(Nhdr)) <= end) {
            ElfW(Nhdr) note;
            std::memcpy(&note, p, sizeof(note));
            const unsigned char* name = p + sizeof(note);
            const unsigned char* desc = name + ((note.n_namesz + 3U) & ~3U);
            if (note.n_type == NT_GNU_BUILD_ID && note.n_namesz == 4 && std::memcmp(name, "GNU", 4) == 0 &&
                desc + note.n_descsz <= end) {
              auto& s = *static_cast<std::string*>(out);
              for (std::uint32_t k = 0; k < note.n_descsz; ++k) s += fmt::format("{:02x}", desc[k]);
              return 1;
            }
            p = desc + ((note.n_descsz + 3U) & ~3U);
          }
        }
        return 1;  // only the executable
      },
      &id);
  return id;
}

std::optional<fs::path> cache_dir() {
  if (const char* d = std::getenv("TRES_CACHE_DIR"); d != nullptr && *d != '\0') {
    if (std::string_view(d) == "none") return std::nullopt;
    return fs::path(d);
  }
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x != nullptr && *x != '\0') return fs::path(x) / "tres";
  if (const char* h = std::getenv("HOME"); h != nullptr && *h != '\0') return fs::path(h) / ".cache" / "tres";
  return std::nullopt;
}

/// A whole file's bytes, in a buffer that is not zeroed first (the copy and the glTF are 1 MB
/// that the read overwrites anyway).
struct FileBytes {
  std::unique_ptr<char[]> data;
  std::size_t size = 0;
  [[nodiscard]] std::string_view view() const { return {data.get(), size}; }
};

std::optional<FileBytes> read_whole(const fs::path& p) {
  std::ifstream in(p, std::ios::binary | std::ios::ate);
  if (!in) return std::nullopt;
  FileBytes bytes;
  bytes.size = static_cast<std::size_t>(std::max<std::streamoff>(in.tellg(), 0));
  bytes.data = std::make_unique_for_overwrite<char[]>(bytes.size);  // not zeroed
  in.seekg(0);
  in.read(bytes.data.get(), static_cast<std::streamsize>(bytes.size));
  if (!in) return std::nullopt;
  return bytes;
}

// The copy: the magic, the judged surfaces (their length first, so that a reader of the model
// alone steps over them), the model, then the checksum of all that.
std::string serialise(const assets::Model& m, const judge::AircraftSurfaces& surfaces) {
  ByteWriter s;
  surfaces.write(s);
  ByteWriter w;
  w.out = kMagic;
  w.text(s.out);
  w.text(m.name);
  w.raw(static_cast<std::uint64_t>(m.parts.size()));
  for (const auto& p : m.parts) {
    w.text(p.name);
    w.text(p.parent);
    w.array(p.positions_ft);
    w.array(p.normals);
    w.array(p.triangles);
    w.raw(p.base_color);
    w.raw(p.node_to_model.matrix());
  }
  w.raw(static_cast<std::uint64_t>(m.markers.size()));
  for (const auto& k : m.markers) {
    w.text(k.name);
    w.text(k.parent);
    w.raw(k.position_ft);
  }
  w.raw(checksum(w.out));
  return w.out;
}

/// The copy's contents after its magic, once its checksum is right; none otherwise.
std::optional<std::string_view> checked_contents(std::string_view bytes) {
  if (bytes.size() < kMagic.size() + sizeof(std::uint64_t) || !bytes.starts_with(kMagic)) return std::nullopt;
  std::uint64_t sum = 0;
  std::memcpy(&sum, bytes.data() + bytes.size() - sizeof(sum), sizeof(sum));
  bytes.remove_suffix(sizeof(sum));
  if (checksum(bytes) != sum) return std::nullopt;
  return bytes.substr(kMagic.size());
}

/// The judged surfaces of a copy (the model after them is left unread).
std::optional<judge::AircraftSurfaces> read_surfaces(std::string_view bytes) {
  const auto contents = checked_contents(bytes);
  if (!contents) return std::nullopt;
  ByteReader r{*contents};
  const std::uint64_t n = r.count(1);
  if (!r.ok) return std::nullopt;
  ByteReader s{r.in.substr(0, n)};
  auto surfaces = judge::AircraftSurfaces::read(s);
  if (!surfaces || !s.in.empty()) return std::nullopt;
  return surfaces;
}

/// The model of a copy (the surfaces before it are stepped over).
std::optional<assets::Model> read_model(std::string_view bytes) {
  const auto contents = checked_contents(bytes);
  if (!contents) return std::nullopt;
  ByteReader r{*contents};
  const std::uint64_t n = r.count(1);
  r.in.remove_prefix(n);
  assets::Model m;
  r.text(m.name);
  const std::uint64_t parts = r.count(1);
  for (std::uint64_t i = 0; r.ok && i < parts; ++i) {
    assets::MeshPart p;
    r.text(p.name);
    r.text(p.parent);
    r.array(p.positions_ft);
    r.array(p.normals);
    r.array(p.triangles);
    r.raw(p.base_color);
    r.raw(p.node_to_model.matrix());
    m.parts.push_back(std::move(p));
  }
  const std::uint64_t markers = r.count(1);
  for (std::uint64_t i = 0; r.ok && i < markers; ++i) {
    assets::Marker k;
    r.text(k.name);
    r.text(k.parent);
    r.raw(k.position_ft);
    m.markers.push_back(std::move(k));
  }
  if (!r.ok || !r.in.empty()) return std::nullopt;
  return m;
}

/// Where the copy for this executable and this glTF is; none when there can be no copy (no
/// cache folder, no build ID, no glTF to key it by).
std::optional<fs::path> copy_path() {
  const auto dir = cache_dir();
  const std::string id = build_id();
  if (!dir || id.empty()) return std::nullopt;
  const auto gltf_bytes = read_whole(assets::assets_dir() / "models" / "aircraft.gltf");
  if (!gltf_bytes) return std::nullopt;
  return *dir / fmt::format("aircraft-{}-{:016x}.bin", id.substr(0, 16), checksum(gltf_bytes->view()));
}

struct Loaded {
  assets::Model model;
  std::optional<judge::AircraftSurfaces> surfaces;  // always set: optional only to be made after the model
};

/// Loads the glTF the usual way and writes the copy for next time (best effort).
Loaded load_and_keep(const std::optional<fs::path>& copy) {
  Loaded a{assets::load_aircraft(), std::nullopt};
  a.surfaces.emplace(a.model);  // the copy holds them whoever writes it: the glTF is the slow part
  if (!copy) return a;
  try {
    const std::string bytes = serialise(a.model, *a.surfaces);
    const fs::path dir = copy->parent_path();
    fs::create_directories(dir);
    // One copy at a time: those of other builds or model files go (disk use stays bounded;
    // two builds sharing the folder only cost each other a reload).
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string name = e.path().filename().string();
      if (name.starts_with("aircraft-") && name.ends_with(".bin") && e.path() != *copy) fs::remove(e.path());
    }
    write_file_atomic(*copy, bytes);
  } catch (const std::exception&) {
    // A read-only or full cache folder: the next run loads the glTF again, nothing else.
  }
  return a;
}

}  // namespace

assets::Model aircraft_model() {
  const auto copy = copy_path();
  if (copy) {
    if (const auto bytes = read_whole(*copy)) {
      if (auto m = read_model(bytes->view())) return std::move(*m);
    }
  }
  return std::move(load_and_keep(copy).model);
}

judge::AircraftSurfaces judged_surfaces() {
  const auto copy = copy_path();
  if (copy) {
    if (const auto bytes = read_whole(*copy)) {
      if (auto s = read_surfaces(bytes->view())) return std::move(*s);
    }
  }
  return std::move(*load_and_keep(copy).surfaces);
}

}  // namespace tres::cli
