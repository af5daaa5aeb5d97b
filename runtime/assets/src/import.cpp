// load_gltf: reads the file, checks the .glb container, lets tinygltf parse the JSON (buffers,
// data URIs, image loading through our checked callback), then runs the import steps that turn
// the tinygltf document into a validated Model. Every failure is an Error naming the file.
#include "glb.hpp"
#include "image_decode.hpp"
#include "import_context.hpp"

#include "penumbra/assets/gltf.hpp"
#include "penumbra/core/file.hpp"
#include "penumbra/core/log.hpp"

#include <algorithm>
#include <climits>
#include <new>
#include <sstream>

namespace penumbra::assets {
namespace detail {

std::string ImportContext::node_label(int i) const {
    const std::string& n = gm.nodes[size_t(i)].name;
    return n.empty() ? fmt::format("node {}", i) : fmt::format("node {} '{}'", i, n);
}
std::string ImportContext::mesh_label(int i) const {
    const std::string& n = gm.meshes[size_t(i)].name;
    return n.empty() ? fmt::format("mesh {}", i) : fmt::format("mesh {} '{}'", i, n);
}
std::string ImportContext::animation_label(int i) const {
    const std::string& n = gm.animations[size_t(i)].name;
    return n.empty() ? fmt::format("animation {}", i) : fmt::format("animation {} '{}'", i, n);
}

namespace {

constexpr const char* kInstancing = "EXT_mesh_gpu_instancing";

// EXT_mesh_gpu_instancing is not supported: say per node exactly what is dropped.
void instancing_warnings(const tinygltf::Model& gm, const std::string& file,
                         std::vector<std::string>& warnings) {
    for (size_t i = 0; i < gm.nodes.size(); ++i) {
        const auto it = gm.nodes[i].extensions.find(kInstancing);
        if (it == gm.nodes[i].extensions.end()) continue;
        size_t count = 0;
        const tinygltf::Value& attributes = it->second.Get("attributes");
        if (attributes.IsObject())
            for (const std::string& key : attributes.Keys()) {
                const int a = attributes.Get(key).GetNumberAsInt();
                if (a >= 0 && size_t(a) < gm.accessors.size())
                    count = std::max(count, size_t(gm.accessors[size_t(a)].count));
            }
        warnings.push_back(fmt::format(
            "{}: node {} '{}': {} is not supported: its {} instance transforms are dropped, so "
            "the mesh is drawn and casts shadows once, at the node's own transform",
            file, i, gm.nodes[i].name, kInstancing, count));
    }
}

// File-system callbacks that only look next to the .gltf (tinygltf also tries the working
// directory, which would make a load depend on where the program runs) and remember what was
// missing so a missing buffer becomes Errc::FileNotFound.
struct FsState {
    std::string base_dir;
    std::vector<std::string> missing;
};

bool file_exists(const std::string& path, void* user) {
    auto& st = *static_cast<FsState*>(user);
    bool inside = path.compare(0, st.base_dir.size(), st.base_dir) == 0;
    bool ok = inside && tinygltf::FileExists(path, nullptr);
    if (!ok && inside) st.missing.push_back(path);
    return ok;
}

// Paths are used as written: tinygltf's default expands them with wordexp (shell syntax).
std::string expand_nothing(const std::string& path, void*) {
    return path;
}

void split_lines(const std::string& text, const std::string& file, std::vector<std::string>& out) {
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
        if (!line.empty()) out.push_back(file + ": " + line);
}

std::string trimmed(std::string s) {
    while (!s.empty() && (s.back() == '\n' || s.back() == ' '))
        s.pop_back();
    for (char& c : s)
        if (c == '\n') c = ';';
    return s;
}

Result<Model> load(const std::filesystem::path& path, const LoadOptions& options,
                   std::vector<std::string>& warnings) {
    const std::string file = path.string();
    auto bytes = file::read_binary(path);
    if (!bytes) return bytes.error();
    if (bytes->size() > size_t(UINT_MAX))
        return Error::make(Errc::Unsupported, "{}: files of 4 GiB or more are not supported", file);

    tinygltf::Model gm;
    tinygltf::TinyGLTF loader;
    FsState fs;
    fs.base_dir = path.has_parent_path() ? path.parent_path().string() : std::string(".");
    loader.SetFsCallbacks(
        {&file_exists, &expand_nothing, &tinygltf::ReadWholeFile, &tinygltf::WriteWholeFile, &fs});
    ImageLoaderState images;
    images.model = &gm;
    images.decode = options.load_images;
    images.file = file;
    loader.SetImageLoader(&load_image_callback, &images);
    // Keeps each object's extras as JSON text too (Node::extras): tinygltf::Value drops nulls
    // and empty objects and narrows integers to int.
    loader.SetStoreOriginalJSONForExtrasAndExtensions(true);

    std::string err, warn;
    bool ok = false;
    if (detail::looks_like_glb(*bytes)) {
        auto layout = check_glb(*bytes, file, warnings);
        if (!layout) return layout.error();
        ok = loader.LoadBinaryFromMemory(&gm, &err, &warn, bytes->data(), unsigned(layout->length),
                                         fs.base_dir);
    } else {
        ok = loader.LoadASCIIFromString(&gm, &err, &warn,
                                        reinterpret_cast<const char*>(bytes->data()),
                                        unsigned(bytes->size()), fs.base_dir);
    }
    warnings.insert(warnings.end(), images.warnings.begin(), images.warnings.end());
    if (!ok) {
        if (images.error) return *images.error;
        if (!fs.missing.empty() && err.find("File not found") != std::string::npos)
            return Error::make(Errc::FileNotFound, "{}: buffer file {} not found ({})", file,
                               fs.missing.front(), trimmed(err));
        return Error::make(Errc::ParseError, "{}: {}", file,
                           err.empty() ? std::string("tinygltf could not parse it") : trimmed(err));
    }
    split_lines(warn, file, warnings);
    // tinygltf reports some problems in `err` even when it succeeds; keep those, less the notes
    // about valid files (a skin without inverse bind matrices means identity, glTF 3.7.3).
    std::vector<std::string> notes;
    split_lines(err, file, notes);
    for (std::string& n : notes)
        if (n.find("'inverseBindMatrices' property is missing") == std::string::npos)
            warnings.push_back(std::move(n));

    // glTF 3.12: a loader must refuse a file whose required extensions it does not support;
    // used-but-optional ones are ignored, with one warning.
    auto supported = [](const std::string& e) { return e == "KHR_lights_punctual"; };
    for (const std::string& e : gm.extensionsRequired)
        if (!supported(e))
            return Error::make(Errc::Unsupported,
                               "{}: requires extension {}, which is not "
                               "supported",
                               file, e);
    std::string ignored;
    for (const std::string& e : gm.extensionsUsed)
        if (!supported(e) && e != kInstancing) ignored += (ignored.empty() ? "" : ", ") + e;
    instancing_warnings(gm, file, warnings);
    if (!ignored.empty())
        warnings.push_back(file + ": extensions used but not supported (ignored): " + ignored);

    ImportContext ctx{gm, file, options, {}};
    Model model;
    model.source = path;
    Status s = import_materials(ctx, images, model);
    if (s) s = import_meshes(ctx, model);
    if (s) s = import_scene(ctx, model);
    if (s) s = import_animations(ctx, model);
    warnings.insert(warnings.end(), ctx.warnings.begin(), ctx.warnings.end());
    if (!s) return s.error();
    return model;
}

} // namespace
} // namespace detail

Result<Model> load_gltf(const std::filesystem::path& file, const LoadOptions& options,
                        LoadReport* report) {
    std::vector<std::string> warnings;
    Result<Model> result = Error{Errc::InvalidData, ""};
    try {
        result = detail::load(file, options, warnings);
    } catch (const std::bad_alloc&) {
        result = Error::make(Errc::InvalidData,
                             "{}: out of memory while loading (sizes in the "
                             "file are implausible)",
                             file.string());
    } catch (const std::exception& e) {
        result = Error::make(Errc::ParseError, "{}: {}", file.string(), e.what());
    }
    for (const std::string& w : warnings)
        log::warn("assets", "{}", w);
    if (!result) log::warn("assets", "load failed: {}", result.error().message);
    if (report) report->warnings.insert(report->warnings.end(), warnings.begin(), warnings.end());
    return result;
}

} // namespace penumbra::assets
