#include "core/scene/obj_loader.h"

#include "core/base/error.h"

#include <tiny_obj_loader.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>

namespace rad {

namespace {

namespace fs = std::filesystem;

constexpr double largestCoordinate = 1e9; // beyond this, single-precision GL loses the scene

std::vector<std::string> splitWords(const std::string& line) {
    std::vector<std::string> w;
    std::istringstream is(line);
    for (std::string t; is >> t;) w.push_back(t);
    return w;
}

// Parses a whole word as a number; false on anything else (empty, trailing junk, overflow).
bool parseNumber(const std::string& word, double& out) {
    const char* s = word.c_str();
    char* end = nullptr;
    errno = 0;
    out = std::strtod(s, &end);
    return end != s && *end == '\0';
}

// Reads a file's text; a missing file, a directory or an unreadable one is an InputError.
std::string readText(const std::string& path, const std::string& what) {
    std::error_code ec;
    if (!fs::exists(path, ec)) throw InputError(path + ": " + what + " not found");
    if (fs::is_directory(path, ec)) throw InputError(path + ": is a directory, not " + what);
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot open " + what + " for reading");
    std::ostringstream os;
    os << in.rdbuf();
    if (in.bad()) throw InputError(path + ": read error");
    return os.str();
}

// Calls fn(lineNumber, words) for every non-empty line, comments removed. Binary data (a NUL
// byte or other control characters) is an error at its line.
void forEachLine(const std::string& text, const std::string& file,
                 const std::function<void(int, const std::vector<std::string>&)>& fn) {
    std::istringstream is(text);
    std::string line;
    int number = 0;
    while (std::getline(is, line)) {
        ++number;
        for (unsigned char c : line)
            if (c == 0 || (c < 32 && c != '\t' && c != '\r'))
                throw InputError(
                    located(file, number, "binary data: this is not a text OBJ/MTL file"));
        if (auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
        auto words = splitWords(line);
        if (!words.empty()) fn(number, words);
    }
}

// The MTL rules: Kd in [0,1) (rho >= 1 makes the system diverge), Ke >= 0, all finite.
// Returns the names of the materials defined.
std::set<std::string> checkMtl(const std::string& text, const std::string& file) {
    std::set<std::string> names;
    std::string current;
    forEachLine(text, file, [&](int line, const std::vector<std::string>& w) {
        auto where = [&](const std::string& m) { return InputError(located(file, line, m)); };
        if (w[0] == "newmtl") {
            if (w.size() < 2) throw where("'newmtl' needs a material name");
            current = w[1];
            names.insert(current);
            return;
        }
        if (w[0] != "Kd" && w[0] != "Ke") return; // other statements do not enter the physics
        if (current.empty()) throw where("'" + w[0] + "' before any 'newmtl'");
        if (w.size() < 4) throw where("'" + w[0] + "' needs three numbers (r g b)");
        for (int c = 1; c <= 3; ++c) {
            double x;
            if (!parseNumber(w[size_t(c)], x) || !std::isfinite(x))
                throw where("'" + w[0] + "': '" + w[size_t(c)] + "' is not a finite number");
            if (w[0] == "Kd" && (x < 0 || x >= 1))
                throw where("material '" + current + "': reflectance Kd " + w[size_t(c)] +
                            " is outside [0, 1) (rho >= 1 makes the radiosity system diverge)");
            if (w[0] == "Ke" && x < 0)
                throw where("material '" + current + "': emission Ke " + w[size_t(c)] +
                            " is negative (E >= 0 in W/m^2)");
            if (w[0] == "Ke" && x > maxEmission)
                throw where("material '" + current + "': emission Ke " + w[size_t(c)] +
                            " is above the limit of 1e9 W/m^2 (16 times the sun's surface)");
        }
    });
    return names;
}

const std::set<std::string> knownStatements = {
    "v",          "vt",        "vn",    "vp",    "f",        "l",        "p",
    "o",          "g",         "s",     "mg",    "usemtl",   "mtllib",   "cstype",
    "deg",        "curv",      "curv2", "surf",  "parm",     "trim",     "hole",
    "scrv",       "sp",        "end",   "bevel", "c_interp", "d_interp", "lod",
    "shadow_obj", "trace_obj", "bmat",  "step",  "maplib",   "usemap"};

struct ObjCheck {
    std::vector<std::pair<int, std::string>> usedMaterials; // (line, name)
    std::vector<std::pair<int, std::string>> mtllibs;
    int faces = 0;
};

// Checks everything tinyobjloader would accept silently: malformed numbers, out-of-range or zero
// indices, faces with fewer than 3 vertices, non-finite or huge coordinates, unknown statements.
ObjCheck checkObj(const std::string& text, const std::string& file) {
    ObjCheck out;
    long vertices = 0;
    forEachLine(text, file, [&](int line, const std::vector<std::string>& w) {
        auto where = [&](const std::string& m) { return InputError(located(file, line, m)); };
        const std::string& key = w[0];
        if (!knownStatements.count(key)) throw where("unknown statement '" + key + "'");
        if (key == "v") {
            if (w.size() < 4) throw where("a vertex needs three coordinates (v x y z)");
            for (size_t c = 1; c < w.size() && c <= 4; ++c) {
                double x;
                if (!parseNumber(w[c], x)) throw where("'" + w[c] + "' is not a number");
                if (!std::isfinite(x))
                    throw where("vertex coordinate '" + w[c] + "' is not finite");
                if (c <= 3 && std::abs(x) > largestCoordinate)
                    throw where("vertex coordinate " + w[c] + " is too large (limit 1e9)");
            }
            ++vertices;
        } else if (key == "f") {
            if (w.size() < 4)
                throw where("a face needs at least 3 vertices, this one has " +
                            std::to_string(w.size() - 1));
            for (size_t k = 1; k < w.size(); ++k) {
                std::string ref = w[k].substr(0, w[k].find('/'));
                char* end = nullptr;
                errno = 0;
                long index = std::strtol(ref.c_str(), &end, 10);
                if (ref.empty() || *end != '\0' || errno == ERANGE)
                    throw where("face vertex '" + w[k] + "' is not an index");
                if (index == 0) throw where("face vertex index 0: OBJ indices start at 1");
                long resolved = index > 0 ? index : vertices + 1 + index;
                if (resolved < 1 || resolved > vertices)
                    throw where("face vertex index " + ref + " is out of range (" +
                                std::to_string(vertices) + " vertices defined so far)");
            }
            ++out.faces;
        } else if (key == "usemtl") {
            if (w.size() < 2) throw where("'usemtl' needs a material name");
            out.usedMaterials.push_back({line, w[1]});
        } else if (key == "mtllib") {
            if (w.size() < 2) throw where("'mtllib' needs a file name");
            for (size_t k = 1; k < w.size(); ++k) out.mtllibs.push_back({line, w[k]});
        }
    });
    return out;
}

// Serves MTL text to tinyobjloader from memory, so that the file read and checked is the one used.
class MemoryMaterialReader : public tinyobj::MaterialReader {
  public:
    explicit MemoryMaterialReader(std::map<std::string, std::string> texts)
        : texts_(std::move(texts)) {}
    bool operator()(const std::string& matId, std::vector<tinyobj::material_t>* materials,
                    std::map<std::string, int>* matMap, std::string* warn,
                    std::string* err) override {
        auto it = texts_.find(matId);
        if (it == texts_.end()) return false;
        std::istringstream is(it->second);
        tinyobj::LoadMtl(matMap, materials, &is, warn, err);
        return true;
    }

  private:
    std::map<std::string, std::string> texts_;
};

Scene buildScene(const std::string& objText, const std::string& file,
                 const std::map<std::string, std::string>& mtlTexts,
                 const std::function<std::string(const std::string&)>& mtlPathOf,
                 const std::function<bool(const std::string&)>& mtlAvailable) {
    if (objText.find_first_not_of(" \t\r\n") == std::string::npos)
        throw InputError(located(file, 0, "empty file: no vertices or faces"));
    ObjCheck check = checkObj(objText, file);
    if (check.faces == 0)
        throw InputError(located(file, 0, "no faces ('f' lines): nothing to light"));

    std::set<std::string> defined;
    for (auto& [line, lib] : check.mtllibs) {
        if (!mtlAvailable(lib))
            throw InputError(located(
                file, line, "material library '" + mtlPathOf(lib) + "' not found or unreadable"));
        auto names = checkMtl(mtlTexts.at(lib), mtlPathOf(lib));
        defined.insert(names.begin(), names.end());
    }
    for (auto& [line, name] : check.usedMaterials)
        if (!defined.count(name))
            throw InputError(
                located(file, line, "material '" + name + "' is not defined in any MTL file"));

    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    std::string warn, err;
    std::istringstream objStream(objText);
    MemoryMaterialReader reader(mtlTexts);
    bool ok = tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &objStream, &reader,
                               /*triangulate=*/false);
    if (!ok) throw InputError(located(file, 0, "cannot parse: " + err));

    Scene scene;
    scene.name = fs::path(file).stem().string();
    for (auto& m : materials)
        scene.addMaterial({m.name,
                           {m.diffuse[0], m.diffuse[1], m.diffuse[2]},
                           {m.emission[0], m.emission[1], m.emission[2]}});
    int fallback = -1; // a grey material for faces that name none

    // One surface per (name, material); faces with the same name and material are merged.
    std::map<std::pair<std::string, int>, std::vector<std::vector<point3>>> groups;
    std::vector<std::pair<std::string, int>> order;
    std::set<std::vector<double>> seen; // to drop exact duplicate polygons
    int duplicates = 0;
    for (size_t si = 0; si < shapes.size(); ++si) {
        const auto& mesh = shapes[si].mesh;
        std::string name =
            shapes[si].name.empty() ? "surface" + std::to_string(si) : shapes[si].name;
        size_t offset = 0;
        for (size_t f = 0; f < mesh.num_face_vertices.size(); ++f) {
            size_t n = mesh.num_face_vertices[f];
            std::vector<point3> loop;
            for (size_t k = 0; k < n; ++k) {
                int vi = mesh.indices[offset + k].vertex_index;
                // The line check above agrees with tinyobjloader on every index; this guards
                // the two parsers against ever disagreeing.
                if (vi < 0 || 3 * size_t(vi) + 2 >= attrib.vertices.size())
                    throw InputError(located(file, 0, "face vertex index out of range"));
                loop.push_back({attrib.vertices[3 * size_t(vi)],
                                attrib.vertices[3 * size_t(vi) + 1],
                                attrib.vertices[3 * size_t(vi) + 2]});
            }
            offset += n;
            int mat = f < mesh.material_ids.size() ? mesh.material_ids[f] : -1;
            if (mat < 0) {
                if (fallback < 0) {
                    fallback = scene.addMaterial({"default", {0.5, 0.5, 0.5}, {0, 0, 0}});
                    scene.warnings.push_back(
                        "some faces name no material: they get grey rho = 0.5, E = 0");
                }
                mat = fallback;
            }
            // The same polygon twice (same vertex cycle) would z-fight in every hemicube.
            std::vector<double> key;
            auto start = std::min_element(loop.begin(), loop.end(), [](auto& a, auto& b) {
                return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z);
            });
            std::rotate(loop.begin(), start, loop.end());
            for (auto& p : loop) key.insert(key.end(), {p.x, p.y, p.z});
            if (!seen.insert(key).second) {
                ++duplicates;
                continue;
            }
            auto g = std::make_pair(name, mat);
            if (!groups.count(g)) order.push_back(g);
            groups[g].push_back(loop);
        }
    }
    std::map<std::string, int> nameUses;
    for (auto& g : order) nameUses[g.first]++;
    int degenerate = 0;
    for (auto& g : order) {
        std::string name = g.first;
        if (nameUses[name] > 1) name += ":" + scene.materials[size_t(g.second)].name;
        degenerate += scene.addSurface(name, g.second, groups[g]);
    }
    if (degenerate > 0)
        scene.warnings.push_back(std::to_string(degenerate) + " degenerate (zero-area) face" +
                                 (degenerate > 1 ? "s" : "") + " dropped");
    if (duplicates > 0)
        scene.warnings.push_back(std::to_string(duplicates) + " duplicate face" +
                                 (duplicates > 1 ? "s" : "") + " dropped");
    if (scene.surfaces.empty())
        throw InputError(
            located(file, 0, "every face is degenerate (zero area): nothing to light"));
    bool emits = false;
    for (auto& s : scene.surfaces)
        if (glm::length(scene.materialOf(s).emission) > 0) emits = true;
    if (!emits)
        scene.warnings.push_back("no surface emits light (no Ke > 0): the result will be black");
    try {
        scene.validate();
    } catch (const InputError& e) {
        throw InputError(located(file, 0, e.what()));
    }
    return scene;
}

} // namespace

Scene loadObj(const std::string& path) {
    std::string text = readText(path, "scene file");
    fs::path dir = fs::path(path).parent_path();
    std::map<std::string, std::string> mtl;
    auto pathOf = [&](const std::string& lib) { return (dir / lib).string(); };
    auto available = [&](const std::string& lib) {
        if (mtl.count(lib)) return true;
        std::error_code ec;
        std::string p = pathOf(lib);
        if (!fs::is_regular_file(p, ec)) return false;
        std::ifstream in(p, std::ios::binary);
        if (!in) return false;
        std::ostringstream os;
        os << in.rdbuf();
        mtl[lib] = os.str();
        return true;
    };
    // Read every MTL first, so the checks and tinyobjloader see the same text.
    for (auto& [line, lib] : checkObj(text, path).mtllibs) available(lib);
    return buildScene(text, path, mtl, pathOf, available);
}

Scene loadObjText(const std::string& objText, const std::string& name, const std::string& mtlText,
                  bool mtlExists) {
    std::map<std::string, std::string> mtl;
    auto pathOf = [](const std::string& lib) { return lib; };
    auto available = [&](const std::string& lib) {
        if (!mtlExists) return false;
        mtl[lib] = mtlText;
        return true;
    };
    return buildScene(objText, name, mtl, pathOf, available);
}

} // namespace rad
