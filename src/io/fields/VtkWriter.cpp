#include "io/fields/VtkWriter.hpp"
#include "io/format/RegularFile.hpp"

#include "core/Error.hpp"
#include "io/case/TimeFolder.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <limits>
#include <ostream>
#include <sstream>

namespace fs = std::filesystem;

namespace wcsph::io {

namespace {

/// One appended array: its XML attributes and its bytes.
struct Block {
    std::string xml; ///< DataArray element without the offset attribute
    std::vector<char> bytes;
};

template <class T>
Block makeBlock(const std::string& type, const std::string& name, int components,
                const std::vector<T>& data) {
    Block b;
    std::ostringstream os;
    os << "<DataArray type=\"" << type << "\"";
    if (!name.empty()) {
        os << " Name=\"" << name << "\"";
    }
    os << " NumberOfComponents=\"" << components << "\" format=\"appended\"";
    b.xml = os.str();
    b.bytes.resize(data.size() * sizeof(T));
    if (!data.empty()) {
        std::copy_n(reinterpret_cast<const char*>(data.data()), b.bytes.size(), b.bytes.data());
    }
    return b;
}

std::vector<double> threeComponents(const std::vector<Vector2>& v) {
    std::vector<double> out(3 * v.size(), 0.0);
    for (std::size_t i = 0; i < v.size(); ++i) {
        out[3 * i] = v[i].x();
        out[3 * i + 1] = v[i].y();
    }
    return out;
}

std::string xmlEscape(const std::string& s) {
    std::string out;
    for (char c : s) {
        switch (c) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        default: out += c;
        }
    }
    return out;
}

std::string xmlUnescape(const std::string& s) {
    std::string out;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (s[i] == '&') {
            const auto semi = s.find(';', i);
            if (semi != std::string::npos) {
                const std::string ent = s.substr(i, semi - i + 1);
                const char* rep = ent == "&amp;"    ? "&"
                                  : ent == "&lt;"   ? "<"
                                  : ent == "&gt;"   ? ">"
                                  : ent == "&quot;" ? "\""
                                  : ent == "&apos;" ? "'"
                                                    : nullptr;
                if (rep) {
                    out += rep;
                    i = semi;
                    continue;
                }
            }
        }
        out += s[i];
    }
    return out;
}

/// Shortest decimal text that reads back to the same double (0.3, not 0.29999999999999999).
std::string exactText(double v) {
    char buf[64];
    const auto res = std::to_chars(buf, buf + sizeof(buf), v);
    return std::string(buf, res.ptr);
}

/// Value of attribute 'name' in the element text 'elem'; false when absent.
bool attribute(const std::string& elem, const std::string& name, std::string& value) {
    std::size_t from = 0;
    for (;;) {
        const auto at = elem.find(name, from);
        if (at == std::string::npos) {
            return false;
        }
        const bool startOk = at > 0 && std::isspace(static_cast<unsigned char>(elem[at - 1]));
        std::size_t p = at + name.size();
        while (p < elem.size() && std::isspace(static_cast<unsigned char>(elem[p]))) {
            ++p;
        }
        if (startOk && p < elem.size() && elem[p] == '=') {
            ++p;
            while (p < elem.size() && std::isspace(static_cast<unsigned char>(elem[p]))) {
                ++p;
            }
            if (p < elem.size() && (elem[p] == '"' || elem[p] == '\'')) {
                const char q = elem[p];
                const auto end = elem.find(q, p + 1);
                if (end == std::string::npos) {
                    return false;
                }
                value = xmlUnescape(elem.substr(p + 1, end - p - 1));
                return true;
            }
        }
        from = at + 1;
    }
}

} // namespace

void writeVtp(const fs::path& file, const ParticleSet& particles, double time) {
    particles.checkConsistent("writeVtp " + file.string());
    const std::size_t n = particles.size();

    std::vector<std::int32_t> kind(n);
    std::vector<std::int64_t> connectivity(n);
    std::vector<std::int64_t> offsets(n);
    for (std::size_t i = 0; i < n; ++i) {
        kind[i] = static_cast<std::int32_t>(particles.kind[i]);
        connectivity[i] = static_cast<std::int64_t>(i);
        offsets[i] = static_cast<std::int64_t>(i + 1);
    }

    std::vector<Block> pointData;
    pointData.push_back(makeBlock("Float64", "U", 3, threeComponents(particles.velocity)));
    pointData.push_back(makeBlock("Float64", "rho", 1, particles.rho));
    pointData.push_back(makeBlock("Float64", "p", 1, particles.p));
    pointData.push_back(makeBlock("Float64", "mass", 1, particles.mass));
    pointData.push_back(makeBlock("Int32", "kind", 1, kind));
    std::vector<std::int64_t> id(particles.id.begin(), particles.id.end());
    pointData.push_back(makeBlock("Int64", "id", 1, id));
    Block points = makeBlock("Float64", "Points", 3, threeComponents(particles.position));
    Block conn = makeBlock("Int64", "connectivity", 1, connectivity);
    Block offs = makeBlock("Int64", "offsets", 1, offsets);

    // Offsets count from the first byte after '_' and include the 8-byte size prefixes.
    std::uint64_t offset = 0;
    const auto element = [&](const Block& b) {
        std::ostringstream os;
        os << b.xml << " offset=\"" << offset << "\"/>\n";
        offset += sizeof(std::uint64_t) + b.bytes.size();
        return os.str();
    };

    std::ostringstream xml;
    xml << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\""
        << " header_type=\"UInt64\">\n"
        << "  <PolyData>\n"
        << "    <FieldData>\n"
        << "      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\""
        << " format=\"ascii\">" << exactText(time) << "</DataArray>\n"
        << "    </FieldData>\n"
        << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfVerts=\"" << n
        << "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
        << "      <PointData Scalars=\"p\" Vectors=\"U\">\n";
    for (const Block& b : pointData) {
        xml << "        " << element(b);
    }
    xml << "      </PointData>\n"
        << "      <Points>\n"
        << "        " << element(points) << "      </Points>\n"
        << "      <Verts>\n"
        << "        " << element(conn) << "        " << element(offs) << "      </Verts>\n"
        << "    </Piece>\n"
        << "  </PolyData>\n"
        << "  <AppendedData encoding=\"raw\">\n"
        << "   _";

    writeFileAtomic(file, [&](std::ostream& os) {
        os << xml.str();
        const auto raw = [&](const Block& b) {
            const std::uint64_t size = b.bytes.size();
            os.write(reinterpret_cast<const char*>(&size), sizeof(size));
            os.write(b.bytes.data(), static_cast<std::streamsize>(b.bytes.size()));
        };
        for (const Block& b : pointData) {
            raw(b);
        }
        raw(points);
        raw(conn);
        raw(offs);
        os << "\n  </AppendedData>\n</VTKFile>\n";
    });
}

std::string vtpFileName(Label index) {
    char buf[64];
    std::snprintf(buf, sizeof(buf), "particles_%06lld.vtp", static_cast<long long>(index));
    return buf;
}

PvdCollection::PvdCollection(fs::path pvd) : pvd_(std::move(pvd)) {
    // A regular file only (a named pipe VTK/particles.pvd must not block), bounded in size.
    std::error_code ec;
    if (!fs::exists(fs::symlink_status(pvd_, ec))) {
        return; // a new collection
    }
    FileRead r = readRegularFile(pvd_, 64u << 20);
    if (r.status == FileStatus::missing) {
        return; // unreadable: written anew
    }
    if (r.status != FileStatus::ok) {
        throw InputError(pvd_.string(), 0, "", r.problem);
    }
    const std::string text = std::move(r.text);
    if (text.find("type=\"Collection\"") == std::string::npos) {
        throw InputError(pvd_.string(), 0, "", "not a VTK Collection file");
    }
    std::size_t from = 0;
    int line = 1;
    std::size_t lineFrom = 0;
    for (;;) {
        const auto at = text.find("<DataSet", from);
        if (at == std::string::npos) {
            break;
        }
        const auto end = text.find('>', at);
        line += static_cast<int>(std::count(text.begin() + static_cast<std::ptrdiff_t>(lineFrom),
                                            text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
        lineFrom = at;
        if (end == std::string::npos) {
            throw InputError(pvd_.string(), line, "DataSet", "unterminated element");
        }
        const std::string elem = text.substr(at, end - at);
        std::string t;
        std::string f;
        if (!attribute(elem, "timestep", t) || !attribute(elem, "file", f)) {
            throw InputError(pvd_.string(), line, "DataSet", "needs timestep and file");
        }
        char* stop = nullptr;
        const double v = std::strtod(t.c_str(), &stop);
        if (stop == t.c_str() || *stop != '\0' || !std::isfinite(v)) {
            throw InputError(pvd_.string(), line, "timestep",
                             "expected a number, found '" + t + "'");
        }
        add(v, f);
        from = end;
    }
}

void PvdCollection::add(double time, std::string file) {
    const auto same = [&](const DataSet& d) {
        return d.file == file ||
               std::abs(d.time - time) <= 1e-12 * std::max(std::abs(d.time), std::abs(time));
    };
    sets_.erase(std::remove_if(sets_.begin(), sets_.end(), same), sets_.end());
    const auto pos = std::upper_bound(sets_.begin(), sets_.end(), time,
                                      [](double t, const DataSet& d) { return t < d.time; });
    sets_.insert(pos, DataSet{time, std::move(file)});
}

void PvdCollection::write() const {
    std::ostringstream os;
    os << "<?xml version=\"1.0\"?>\n"
       << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
       << "  <Collection>\n";
    for (const DataSet& d : sets_) {
        os << "    <DataSet timestep=\"" << exactText(d.time) << "\" group=\"\" part=\"0\" file=\""
           << xmlEscape(d.file) << "\"/>\n";
    }
    os << "  </Collection>\n</VTKFile>\n";
    if (pvd_.has_parent_path()) {
        fs::create_directories(pvd_.parent_path());
    }
    writeFileAtomic(pvd_, os.str());
}

fs::path writeVtkTime(const fs::path& caseDir, const ParticleSet& particles, double time,
                      Label index) {
    const fs::path dir = caseDir / "VTK";
    fs::create_directories(dir);
    const std::string name = vtpFileName(index);
    writeVtp(dir / name, particles, time);
    PvdCollection pvd(dir / "particles.pvd");
    pvd.add(time, name);
    pvd.write();
    return dir / name;
}

} // namespace wcsph::io
