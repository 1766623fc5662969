#include "core/scene/obj_loader.h"

#include "core/base/error.h"
#include "core/io/text_file.h"
#include "core/io/utf8.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <string_view>

namespace rad {

namespace {

namespace fs = std::filesystem;

constexpr double largestCoordinate = 1e9; // beyond this, single-precision GL loses the scene
constexpr size_t largestFace = 10000;     // vertices of one face

using Words = std::vector<std::string>;

// Parses a whole word as a number; false on anything else (empty, trailing junk, overflow).
bool parseNumber(const std::string& word, double& out) {
    const char* s = word.c_str();
    char* end = nullptr;
    errno = 0;
    out = std::strtod(s, &end);
    return end != s && *end == '\0';
}

// The words after the keyword, joined by one space: a name ("newmtl my lamp" is "my lamp").
std::string nameOf(const Words& w) {
    std::string name;
    for (size_t k = 1; k < w.size(); ++k) name += (k > 1 ? " " : "") + w[k];
    return name;
}

// The one reading of a text file, for every statement: a UTF-8 byte-order mark is skipped;
// "\n", "\r\n" and a lone "\r" each end a line; '#' starts a comment; words are separated by
// spaces and tabs. Calls fn(lineNumber, words) for every line with words. Control characters
// (binary data) and bytes that are not UTF-8 are errors at their line.
void forEachLine(std::string_view text, const std::string& file,
                 const std::function<void(int, const Words&)>& fn) {
    if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
    int number = 0;
    size_t pos = 0;
    while (pos < text.size()) {
        size_t end = text.find_first_of("\r\n", pos);
        if (end == std::string_view::npos) end = text.size();
        std::string_view line = text.substr(pos, end - pos);
        pos = end;
        if (pos < text.size() && text[pos] == '\r') ++pos;
        if (pos < text.size() && text[pos] == '\n') ++pos;
        ++number;
        for (unsigned char c : line)
            if (c < 32 && c != '\t')
                throw InputError(
                    located(file, number, "binary data: this is not a text OBJ/MTL file"));
        if (auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
        if (size_t bad = invalidUtf8At(line); bad != std::string_view::npos) {
            char msg[160];
            std::snprintf(msg, sizeof msg,
                          "byte 0x%02X at column %zu is not UTF-8 (text must be UTF-8; "
                          "save the file as UTF-8)",
                          unsigned((unsigned char)line[bad]), bad + 1);
            throw InputError(located(file, number, msg));
        }
        Words words;
        for (size_t k = 0; k < line.size();) {
            size_t start = line.find_first_not_of(" \t", k);
            if (start == std::string_view::npos) break;
            size_t stop = std::min(line.find_first_of(" \t", start), line.size());
            words.emplace_back(line.substr(start, stop - start));
            k = stop;
        }
        if (!words.empty()) fn(number, words);
    }
}

// What one material's MTL text gave beyond Kd and Ke, with the lines, for the checks that
// need the whole material (a mirror needs Ks, glass needs Ni).
struct MtlSeen {
    int ksLine = 0, nsLine = 0, niLine = 0, illumLine = 0, kdLine = 0;
};

// The specular model a material's statements ask for, or an error at the line that asks.
// illum 3 and 5: a mirror (reflectance Ks); 4, 6 and 7: glass (Fresnel dielectric of index Ni,
// no diffuse part); otherwise Ks > 0 is a glossy highlight, which needs its exponent Ns.
void finishMaterial(Material& m, const MtlSeen& seen, const std::string& file) {
    Specular& sp = m.specular;
    auto at = [&](int line, const std::string& msg) {
        return InputError(located(file, line, "material '" + m.name + "': " + msg));
    };
    const bool anyKs = sp.ks.r > 0 || sp.ks.g > 0 || sp.ks.b > 0;
    const std::string illum = "illum " + std::to_string(sp.illum);
    if (sp.illum == 3 || sp.illum == 5) {
        if (!anyKs) throw at(seen.illumLine, illum + " (a mirror) needs Ks > 0, its reflectance");
        sp.kind = SpecularKind::mirror;
    } else if (sp.illum == 4 || sp.illum == 6 || sp.illum == 7) {
        if (!seen.niLine)
            throw at(seen.illumLine, illum + " (glass) needs Ni, its index of refraction");
        if (m.rho.r > 0 || m.rho.g > 0 || m.rho.b > 0)
            throw at(seen.kdLine, illum + " (glass) is a clear dielectric with no diffuse part: "
                                          "give Kd 0 0 0");
        sp.kind = SpecularKind::glass;
    } else if (anyKs && sp.illum != 0 && sp.illum != 1) {
        if (!seen.nsLine)
            throw at(seen.ksLine, "Ks > 0 (a glossy highlight) needs Ns, its exponent");
        sp.kind = SpecularKind::glossy;
    }
    if (sp.kind == SpecularKind::mirror || sp.kind == SpecularKind::glossy)
        for (int c = 0; c < 3; ++c)
            if (m.rho[c] + sp.ks[c] > 1)
                throw at(seen.ksLine, "Kd + Ks is above 1 in a band: the surface would reflect "
                                      "more light than it receives");
}

// The materials of one MTL text. Kd in [0,1) (rho >= 1 makes the system diverge), Ke >= 0,
// all finite; Ks and Tf in [0, 1], Ns in [0, 1e4], Ni in [1, 10], d and Tr in [0, 1], illum an
// integer 0-10; other statements do not enter the physics.
void readMtl(const std::string& text, const std::string& file, std::vector<Material>& out) {
    int current = -1;
    MtlSeen seen;
    auto finish = [&] {
        if (current >= 0) finishMaterial(out[size_t(current)], seen, file);
        seen = {};
    };
    forEachLine(text, file, [&](int line, const Words& w) {
        auto where = [&](const std::string& m) { return InputError(located(file, line, m)); };
        if (w[0] == "newmtl") {
            if (w.size() < 2) throw where("'newmtl' needs a material name");
            finish();
            out.push_back({nameOf(w), {0, 0, 0}, {0, 0, 0}});
            current = int(out.size()) - 1;
            return;
        }
        const std::string& key = w[0];
        const bool colour = key == "Kd" || key == "Ke" || key == "Ks" || key == "Tf";
        const bool scalar =
            key == "Ns" || key == "Ni" || key == "d" || key == "Tr" || key == "illum";
        if (!colour && !scalar) return;
        if (current < 0) throw where("'" + key + "' before any 'newmtl'");
        Material& m = out[size_t(current)];
        auto number = [&](size_t k) {
            double x;
            if (!parseNumber(w[k], x) || !std::isfinite(x))
                throw where("'" + key + "': '" + w[k] + "' is not a finite number");
            return x;
        };
        if (scalar) {
            if (w.size() != 2) throw where("'" + key + "' needs one number");
            const double x = number(1);
            auto range = [&](double lo, double hi, const std::string& what) {
                if (x < lo || x > hi) throw where("material '" + m.name + "': " + what);
            };
            Specular& sp = m.specular;
            if (key == "Ns") {
                range(0, 1e4, "exponent Ns " + w[1] + " is outside [0, 10000]");
                sp.ns = x, seen.nsLine = line;
            } else if (key == "Ni") {
                range(1, 10,
                      "index of refraction Ni " + w[1] +
                          " is outside [1, 10] (the outside of every surface is vacuum)");
                sp.ior = x, seen.niLine = line;
            } else if (key == "d" || key == "Tr") {
                range(0, 1, "'" + key + "' " + w[1] + " is outside [0, 1]");
                sp.dissolve = key == "d" ? x : 1 - x;
            } else {
                if (x != std::floor(x) || x < 0 || x > 10)
                    throw where("material '" + m.name + "': illum " + w[1] +
                                " is not an illumination model (an integer 0-10)");
                sp.illum = int(x), seen.illumLine = line;
            }
            return;
        }
        if (w.size() < 4) throw where("'" + key + "' needs three numbers (r g b)");
        for (int c = 1; c <= 3; ++c) {
            const double x = number(size_t(c));
            if (key == "Kd" && (x < 0 || x >= 1))
                throw where("material '" + m.name + "': reflectance Kd " + w[size_t(c)] +
                            " is outside [0, 1) (rho >= 1 makes the radiosity system diverge)");
            if ((key == "Ks" || key == "Tf") && (x < 0 || x > 1))
                throw where("material '" + m.name + "': " + key + " " + w[size_t(c)] +
                            " is outside [0, 1]");
            if (key == "Ke" && x < 0)
                throw where("material '" + m.name + "': emission Ke " + w[size_t(c)] +
                            " is negative (E >= 0 in W/m^2)");
            if (key == "Ke" && x > maxEmission)
                throw where("material '" + m.name + "': emission Ke " + w[size_t(c)] +
                            " is above the limit of 1e9 W/m^2 (16 times the sun's surface)");
            if (key == "Kd") m.rho[c - 1] = x, seen.kdLine = line;
            if (key == "Ke") m.emission[c - 1] = x;
            if (key == "Ks") m.specular.ks[c - 1] = x, seen.ksLine = line;
            if (key == "Tf") m.specular.tf[c - 1] = x;
        }
    });
    finish();
}

const std::set<std::string> knownStatements = {
    "v",          "vt",        "vn",    "vp",    "f",        "l",        "p",
    "o",          "g",         "s",     "mg",    "usemtl",   "mtllib",   "cstype",
    "deg",        "curv",      "curv2", "surf",  "parm",     "trim",     "hole",
    "scrv",       "sp",        "end",   "bevel", "c_interp", "d_interp", "lod",
    "shadow_obj", "trace_obj", "bmat",  "step",  "maplib",   "usemap"};

struct ObjFace {
    int line = 0;
    int shape = 0;              // index into ObjText::shapes
    std::string material;       // the 'usemtl' in force; empty: none
    std::vector<long> vertices; // 0-based
    std::vector<long> normals;  // 0-based, one per vertex (v//vn, v/vt/vn); empty: none given
};

struct ObjShape {
    std::string name; // from 'o' or 'g'; empty: none
    bool hasFaces = false;
    bool hasOther = false; // 'l' or 'p' elements
};

// The OBJ as read: vertices, faces with their name and material, the material libraries.
struct ObjText {
    std::vector<point3> vertices;
    std::vector<vec3> normals; // 'vn', normalised
    std::vector<ObjFace> faces;
    std::vector<ObjShape> shapes{1};
    std::vector<std::pair<int, std::string>> usedMaterials; // (line, name)
    std::vector<std::pair<int, std::string>> mtllibs;
};

// One integer of a face vertex "v/vt/vn": false when it is not a whole integer.
bool parseIndex(const std::string& text, long& out) {
    char* end = nullptr;
    errno = 0;
    out = std::strtol(text.c_str(), &end, 10);
    return !text.empty() && *end == '\0' && errno != ERANGE;
}

// A vertex statement "v x y z [w]": three finite coordinates within the limit.
template <class Where> point3 readVertex(const Words& w, Where&& where) {
    if (w.size() < 4) throw where("a vertex needs three coordinates (v x y z)");
    double xyz[3];
    for (size_t c = 1; c < w.size() && c <= 4; ++c) {
        double x;
        if (!parseNumber(w[c], x)) throw where("'" + w[c] + "' is not a number");
        if (!std::isfinite(x)) throw where("vertex coordinate '" + w[c] + "' is not finite");
        if (c <= 3 && std::abs(x) > largestCoordinate)
            throw where("vertex coordinate " + w[c] + " is too large (limit 1e9)");
        if (c <= 3) xyz[c - 1] = x;
    }
    return {xyz[0], xyz[1], xyz[2]};
}

// A normal statement "vn x y z": finite, with a direction; returned unit.
template <class Where> vec3 readNormal(const Words& w, Where&& where) {
    if (w.size() != 4) throw where("a normal needs three coordinates (vn x y z)");
    vec3 n;
    for (int c = 0; c < 3; ++c) {
        double x;
        if (!parseNumber(w[size_t(c) + 1], x))
            throw where("'" + w[size_t(c) + 1] + "' is not a number");
        if (!std::isfinite(x))
            throw where("normal coordinate '" + w[size_t(c) + 1] + "' is not finite");
        n[c] = x;
    }
    // Scaled by its largest component first: any finite non-zero vector has a direction.
    const double largest = std::max({std::abs(n.x), std::abs(n.y), std::abs(n.z)});
    if (largest > 0) n /= largest;
    const double length = glm::length(n);
    if (!(length > 0))
        throw where("the normal (" + w[1] + ", " + w[2] + ", " + w[3] +
                    ") has no direction (zero length)");
    return n / length;
}

// A face statement "f v[/vt][/vn] ...": its vertices (and normals, all or none) as 0-based
// indices into what `out` holds so far (negative indices count back from the last).
template <class Where>
ObjFace readFace(const Words& w, int line, const ObjText& out, const std::string& material,
                 Where&& where) {
    if (w.size() < 4)
        throw where("a face needs at least 3 vertices, this one has " +
                    std::to_string(w.size() - 1));
    if (w.size() - 1 > largestFace)
        throw where("a face of " + std::to_string(w.size() - 1) +
                    " vertices is more than the limit of " + std::to_string(largestFace));
    ObjFace face{line, int(out.shapes.size()) - 1, material, {}, {}};
    long count = long(out.vertices.size());
    const long normalCount = long(out.normals.size());
    size_t withNormal = 0;
    for (size_t k = 1; k < w.size(); ++k) {
        std::string parts[3];
        size_t n = 0;
        for (size_t start = 0;; ++n) {
            size_t slash = w[k].find('/', start);
            if (n < 3) parts[n] = w[k].substr(start, slash - start);
            if (slash == std::string::npos) break;
            start = slash + 1;
        }
        long index = 0, other = 0;
        if (n > 2 || !parseIndex(parts[0], index) ||
            (!parts[1].empty() && !parseIndex(parts[1], other)) ||
            (!parts[2].empty() && !parseIndex(parts[2], other)))
            throw where("face vertex '" + w[k] +
                        "' is not an index (the forms are v, v/vt, v//vn, v/vt/vn)");
        if (index == 0) throw where("face vertex index 0: OBJ indices start at 1");
        for (int p = 1; p <= 2; ++p)
            if (!parts[p].empty() && std::strtol(parts[p].c_str(), nullptr, 10) == 0)
                throw where("face vertex '" + w[k] + "': " + (p == 1 ? "texture" : "normal") +
                            " index 0: OBJ indices start at 1");
        long resolved = index > 0 ? index : count + 1 + index;
        if (resolved < 1 || resolved > count)
            throw where("face vertex index " + parts[0] + " is out of range (" +
                        std::to_string(count) + " vertices defined so far)");
        face.vertices.push_back(resolved - 1);
        if (!parts[2].empty()) {
            const long given = std::strtol(parts[2].c_str(), nullptr, 10);
            const long normal = given > 0 ? given : normalCount + 1 + given;
            if (normal < 1 || normal > normalCount)
                throw where("face vertex '" + w[k] + "': normal index " + parts[2] +
                            " is out of range (" + std::to_string(normalCount) +
                            " normals defined so far)");
            face.normals.push_back(normal - 1);
            ++withNormal;
        }
    }
    if (withNormal != 0 && withNormal != face.vertices.size())
        throw where("the face gives normals (v//vn or v/vt/vn) for " + std::to_string(withNormal) +
                    " of its " + std::to_string(face.vertices.size()) +
                    " vertices: give one for each, or none");
    return face;
}

// Reads the OBJ statements the suite uses and refuses what it cannot read right: malformed
// numbers, zero or out-of-range indices, faces of fewer than 3 vertices, non-finite or huge
// coordinates, normals that are not finite or have no direction, faces that give normals for
// some of their vertices only, unknown statements.
ObjText readObj(const std::string& text, const std::string& file) {
    ObjText out;
    std::string material;
    auto newShape = [&](const Words& w, bool keepWithOther) {
        const ObjShape& cur = out.shapes.back();
        // An unnamed shape is named by its place among those kept: keep the count exact.
        if (!(cur.hasFaces || (keepWithOther && cur.hasOther))) out.shapes.pop_back();
        out.shapes.push_back({nameOf(w)});
    };
    forEachLine(text, file, [&](int line, const Words& w) {
        auto where = [&](const std::string& m) { return InputError(located(file, line, m)); };
        const std::string& key = w[0];
        if (!knownStatements.count(key)) throw where("unknown statement '" + key + "'");
        if (key == "v") {
            out.vertices.push_back(readVertex(w, where));
        } else if (key == "vn") {
            out.normals.push_back(readNormal(w, where));
        } else if (key == "f") {
            out.faces.push_back(readFace(w, line, out, material, where));
            out.shapes.back().hasFaces = true;
        } else if (key == "l" || key == "p") {
            out.shapes.back().hasOther = true;
        } else if (key == "o" || key == "g") {
            newShape(w, key == "o");
        } else if (key == "usemtl") {
            if (w.size() < 2) throw where("'usemtl' needs a material name");
            material = nameOf(w);
            out.usedMaterials.push_back({line, material});
        } else if (key == "mtllib") {
            if (w.size() < 2) throw where("'mtllib' needs a file name");
            for (size_t k = 1; k < w.size(); ++k) out.mtllibs.push_back({line, w[k]});
        }
    });
    return out;
}

// A face's loop in its own plane: the two coordinates across its largest normal component,
// exact repeats of a vertex removed. Empty when the face has no area to speak of (it is dropped
// later as degenerate).
std::vector<glm::dvec2> planarLoop(const std::vector<point3>& loop, double size, double& area) {
    vec3 n = newellNormal(loop);
    area = glm::length(n) / 2;
    if (!(area > 1e-12 * size * size)) return {};
    int axis = std::abs(n.x) > std::abs(n.y) ? (std::abs(n.x) > std::abs(n.z) ? 0 : 2)
                                             : (std::abs(n.y) > std::abs(n.z) ? 1 : 2);
    std::vector<glm::dvec2> p;
    for (auto& v : loop) {
        glm::dvec2 q = axis == 0   ? glm::dvec2(v.y, v.z)
                       : axis == 1 ? glm::dvec2(v.z, v.x)
                                   : glm::dvec2(v.x, v.y);
        if (p.empty() || q != p.back()) p.push_back(q);
    }
    while (p.size() > 1 && p.front() == p.back()) p.pop_back();
    if (p.size() < 3) return {};
    return p;
}

std::string shortDistance(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", x);
    return buf;
}

double cross2(glm::dvec2 a, glm::dvec2 c) {
    return a.x * c.y - a.y * c.x;
}

double pointSegment(glm::dvec2 q, glm::dvec2 a, glm::dvec2 c) {
    glm::dvec2 d = c - a;
    double t = std::clamp(glm::dot(q - a, d) / glm::dot(d, d), 0.0, 1.0);
    return glm::length(q - (a + t * d));
}

// The distance between segments ac and ef: 0 when they cross.
double segmentDistance(glm::dvec2 a, glm::dvec2 c, glm::dvec2 e, glm::dvec2 f) {
    double d1 = cross2(c - a, e - a), d2 = cross2(c - a, f - a);
    double d3 = cross2(f - e, a - e), d4 = cross2(f - e, c - e);
    if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
        return 0.0;
    return std::min({pointSegment(a, e, f), pointSegment(c, e, f), pointSegment(e, a, c),
                     pointSegment(f, a, c)});
}

// True when two edges of the loop that are not neighbours come within eps of each other. A
// sweep along x: the edges sorted by their left end, each compared only with the edges that
// start before its right end (plus eps) — n log n for the faces meshes hold, rather than n².
bool edgesMeet(const std::vector<glm::dvec2>& p, double eps) {
    const size_t m = p.size();
    std::vector<size_t> order(m);
    std::vector<double> lo(m), hi(m);
    for (size_t i = 0; i < m; ++i) {
        order[i] = i;
        lo[i] = std::min(p[i].x, p[(i + 1) % m].x);
        hi[i] = std::max(p[i].x, p[(i + 1) % m].x);
    }
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return lo[a] < lo[b]; });
    for (size_t k = 0; k < m; ++k) {
        const size_t i = order[k];
        const double iyLo = std::min(p[i].y, p[(i + 1) % m].y) - eps;
        const double iyHi = std::max(p[i].y, p[(i + 1) % m].y) + eps;
        for (size_t l = k + 1; l < m && lo[order[l]] <= hi[i] + eps; ++l) {
            const size_t j = order[l];
            const size_t d = i > j ? i - j : j - i;
            if (d == 1 || d == m - 1) continue; // neighbours share a vertex
            glm::dvec2 e = p[j], f = p[(j + 1) % m];
            if (std::max(e.y, f.y) < iyLo || std::min(e.y, f.y) > iyHi) continue;
            if (segmentDistance(p[i], p[(i + 1) % m], e, f) <= eps) return true;
        }
    }
    return false;
}

// A face that touches or crosses itself (a hole given in bridged "keyhole" form, a bow tie)
// has no single area the mesher can keep: refused. Checked in the face's plane, edges that
// are not neighbours must stay apart; neighbours must not fold back onto each other. What is
// refused names its cause: two vertices closer than the tolerance (1e-9 of the face's size),
// a face thinner than it (a sliver), or a loop that really meets itself.
void checkSimple(const std::vector<point3>& loop, const std::string& file, int line) {
    Bounds b;
    for (auto& v : loop) b.add(v);
    const double size = b.diagonal();
    double area = 0;
    const std::vector<glm::dvec2> p = planarLoop(loop, size, area);
    const size_t m = p.size();
    if (m < 3) return;
    const double eps = 1e-9 * size;
    auto refuse = [&](const std::string& why) { throw InputError(located(file, line, why)); };
    double shortest = size;
    for (size_t i = 0; i < m; ++i)
        shortest = std::min(shortest, glm::length(p[(i + 1) % m] - p[i]));
    bool meets = shortest <= eps;
    for (size_t i = 0; i < m && !meets; ++i) {
        glm::dvec2 a = p[i], c = p[(i + 1) % m], e = p[(i + 2) % m];
        // Neighbours fold back when the corner between them turns by 180 degrees.
        meets = std::abs(cross2(c - a, e - c)) <= eps * glm::length(c - a) &&
                glm::dot(c - a, e - c) < 0;
    }
    if (!meets) meets = m > 3 && edgesMeet(p, eps);
    if (!meets) return;
    // Twice the area over the size is the face's width where it is a thin strip.
    if (2 * area / size <= 10 * eps)
        refuse("the face is too thin to mesh (a sliver " + shortDistance(2 * area / size) +
               " wide and " + shortDistance(size) + " long): widen it or drop it");
    if (shortest <= eps)
        refuse("the face has two vertices " + shortDistance(shortest) +
               " apart, closer than its tolerance (1e-9 of its size " + shortDistance(size) +
               "): merge them or drop one");
    refuse("the face touches or crosses itself: give a polygon with a hole as simple polygons, "
           "not in bridged (keyhole) form");
}

// Every library the OBJ names is read, each once, before any name is looked up.
std::vector<Material>
readLibraries(const ObjText& obj, const std::string& file,
              const std::function<const std::string*(const std::string&)>& mtlTextOf,
              const std::function<std::string(const std::string&)>& mtlPathOf) {
    std::vector<Material> materials;
    std::set<std::string> read;
    for (auto& [line, lib] : obj.mtllibs) {
        if (!read.insert(lib).second) continue;
        const std::string* text = mtlTextOf(lib);
        if (!text)
            throw InputError(located(
                file, line, "material library '" + mtlPathOf(lib) + "' not found or unreadable"));
        readMtl(*text, mtlPathOf(lib), materials);
    }
    return materials;
}

// The faces by surface: one group per (shape name, material), in the order first met, exact
// duplicate polygons (the same vertex cycle) dropped and counted.
struct FaceGroups {
    std::map<std::pair<std::string, int>, std::vector<std::vector<point3>>> loops;
    std::map<std::pair<std::string, int>, std::vector<std::vector<vec3>>> normals;
    std::vector<std::pair<std::string, int>> order;
    int duplicates = 0;
};

FaceGroups groupFaces(const ObjText& obj, const std::string& file, Scene& scene,
                      const std::map<std::string, int>& materialIndex) {
    // Unnamed shapes are named by their place among the shapes kept.
    std::vector<std::string> shapeNames;
    for (size_t si = 0; si < obj.shapes.size(); ++si)
        shapeNames.push_back(obj.shapes[si].name.empty() ? "surface" + std::to_string(si)
                                                         : obj.shapes[si].name);
    int fallback = -1; // a grey material for faces that name none
    FaceGroups out;
    std::set<std::vector<double>> seen; // to drop exact duplicate polygons
    for (auto& face : obj.faces) {
        std::vector<point3> loop;
        for (long vi : face.vertices) loop.push_back(obj.vertices[size_t(vi)]);
        std::vector<vec3> normals;
        for (long ni : face.normals) normals.push_back(obj.normals[size_t(ni)]);
        checkSimple(loop, file, face.line);
        int mat = face.material.empty() ? -1 : materialIndex.at(face.material);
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
        if (!normals.empty())
            std::rotate(normals.begin(), normals.begin() + (start - loop.begin()), normals.end());
        std::rotate(loop.begin(), start, loop.end());
        for (auto& p : loop) key.insert(key.end(), {p.x, p.y, p.z});
        if (!seen.insert(key).second) {
            ++out.duplicates;
            continue;
        }
        auto g = std::make_pair(shapeNames[size_t(face.shape)], mat);
        if (!out.loops.count(g)) out.order.push_back(g);
        out.loops[g].push_back(loop);
        out.normals[g].push_back(std::move(normals));
    }
    return out;
}

// The warnings of a scene read (faces dropped, nothing emits), then its check, its message
// located in the file.
void finishScene(Scene& scene, const std::string& file, int degenerate, int duplicates) {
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
}

Scene buildScene(const std::string& objText, const std::string& file,
                 const std::function<const std::string*(const std::string&)>& mtlTextOf,
                 const std::function<std::string(const std::string&)>& mtlPathOf) {
    if (objText.find_first_not_of(" \t\r\n") == std::string::npos)
        throw InputError(located(file, 0, "empty file: no vertices or faces"));
    ObjText obj = readObj(objText, file);
    if (obj.faces.empty())
        throw InputError(located(file, 0, "no faces ('f' lines): nothing to light"));
    const std::vector<Material> materials = readLibraries(obj, file, mtlTextOf, mtlPathOf);
    Scene scene;
    // The file name is bytes: a name that is not UTF-8 is shown with U+FFFD in its place.
    scene.name = sanitizeUtf8(fs::path(file).stem().string());
    std::map<std::string, int> materialIndex; // the first definition of a name wins, said so
    std::set<std::string> warned;
    for (auto& m : materials)
        if (!materialIndex.emplace(m.name, scene.addMaterial(m)).second &&
            warned.insert(m.name).second)
            scene.warnings.push_back("material '" + m.name +
                                     "' is defined more than once: the first definition is kept");
    for (auto& [line, name] : obj.usedMaterials)
        if (!materialIndex.count(name))
            throw InputError(
                located(file, line, "material '" + name + "' is not defined in any MTL file"));
    FaceGroups groups = groupFaces(obj, file, scene, materialIndex);
    std::map<std::string, int> nameUses;
    for (auto& g : groups.order) nameUses[g.first]++;
    int degenerate = 0;
    for (auto& g : groups.order) {
        std::string name = g.first;
        if (nameUses[name] > 1) name += ":" + scene.materials[size_t(g.second)].name;
        degenerate += scene.addSurface(name, g.second, groups.loops[g], groups.normals[g]);
    }
    finishScene(scene, file, degenerate, groups.duplicates);
    return scene;
}

} // namespace

Scene loadObj(const std::string& path) {
    std::string text = readTextFile(path, "scene file");
    fs::path dir = fs::path(path).parent_path();
    std::map<std::string, std::string> mtl;
    auto pathOf = [&](const std::string& lib) { return (dir / lib).string(); };
    auto textOf = [&](const std::string& lib) -> const std::string* {
        std::string p = pathOf(lib);
        std::error_code ec;
        if (!fs::exists(p, ec)) return nullptr;
        return &(mtl[lib] = readTextFile(p, "material library"));
    };
    return buildScene(text, path, textOf, pathOf);
}

Scene loadObjText(const std::string& objText, const std::string& name, const std::string& mtlText,
                  bool mtlExists) {
    auto pathOf = [](const std::string& lib) { return lib; };
    auto textOf = [&](const std::string&) { return mtlExists ? &mtlText : nullptr; };
    return buildScene(objText, name, textOf, pathOf);
}

} // namespace rad
