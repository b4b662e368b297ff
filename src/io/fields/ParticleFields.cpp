/// \file ParticleFields.cpp
/// \brief Single fields and whole particle directories (see FieldReader.cpp, FieldWriter.cpp).

#include "io/fields/ParticleFields.hpp"

#include "core/Error.hpp"
#include "io/fields/FieldFile.hpp"

#include <sstream>
#include <unordered_map>

namespace wcsph::io {

namespace {

using detail::FieldClass;
using detail::ParsedField;
using detail::parseField;

std::vector<Vector2> toVectors(const std::vector<double>& r) {
    std::vector<Vector2> v(r.size() / 3);
    for (std::size_t i = 0; i < v.size(); ++i) {
        v[i] = Vector2(r[3 * i], r[3 * i + 1]);
    }
    return v;
}

const char* kindName(Label k) {
    switch (k) {
    case 0: return "fluid";
    case 1: return "wall";
    case 2: return "inlet";
    case 3: return "outlet";
    default: return "?";
    }
}

/// Index of the first vector whose z component is not 0, or npos. The solver is 2D: a z
/// component the reader dropped silently would be a silently different input.
std::size_t firstNonZeroZ(const std::vector<double>& r) {
    for (std::size_t i = 2; i < r.size(); i += 3) {
        if (r[i] != 0.0) {
            return i / 3;
        }
    }
    return std::string::npos;
}

std::string zMessage(std::size_t i, const std::string& who, double z) {
    std::ostringstream os;
    os.precision(6);
    os << who << ": z component " << z << " is not 0 (the solver is 2D)";
    (void)i;
    return os.str();
}

void checkZ(const std::filesystem::path& file, const ParsedField& f) {
    const std::size_t i = firstNonZeroZ(f.real);
    if (i != std::string::npos) {
        throw InputError(file.string(), fieldValueLine(file, i), "",
                         zMessage(i, "value " + std::to_string(i), f.real[3 * i + 2]));
    }
}

void checkCount(const std::filesystem::path& file, const ParsedField& f, std::size_t n) {
    if (f.count != n) {
        throw InputError(file.string(), f.countLine, "",
                         std::to_string(f.count) + " values, expected " + std::to_string(n) +
                             " (the count in positions): all fields must have the same length");
    }
}

} // namespace

std::vector<Scalar> readScalarField(const std::filesystem::path& file) {
    return parseField(file, FieldClass::scalar).real;
}

std::vector<Vector2> readVectorField(const std::filesystem::path& file) {
    const ParsedField f = parseField(file, FieldClass::vector);
    checkZ(file, f);
    return toVectors(f.real);
}

std::vector<Label> readLabelField(const std::filesystem::path& file) {
    return parseField(file, FieldClass::label).label;
}

int fieldValueLine(const std::filesystem::path& file, std::size_t index) {
    for (const FieldClass cls : {FieldClass::vector, FieldClass::scalar, FieldClass::label}) {
        try {
            const ParsedField f = parseField(file, cls, true);
            return index < f.valueLines.size() ? f.valueLines[index] : 0;
        } catch (const Error&) {
            // wrong class (or a broken file): try the next class, 0 in the end
        }
    }
    return 0;
}

void writeParticles(const std::filesystem::path& dir, const ParticleSet& particles,
                    const FieldWriteOptions& opt) {
    particles.checkConsistent("writeParticles " + dir.string());
    std::filesystem::create_directories(dir);
    FieldWriteOptions o = opt;
    if (o.location.empty()) {
        o.location = (dir.parent_path().filename() / dir.filename()).generic_string();
    }
    writeVectorField(dir / "positions", particles.position, o);
    writeVectorField(dir / "U", particles.velocity, o);
    writeScalarField(dir / "rho", particles.rho, o);
    writeScalarField(dir / "p", particles.p, o);
    writeScalarField(dir / "mass", particles.mass, o);
    std::vector<Label> kinds(particles.size());
    for (std::size_t i = 0; i < kinds.size(); ++i) {
        kinds[i] = static_cast<Label>(particles.kind[i]);
    }
    writeLabelField(dir / "kind", kinds, o);
    writeLabelField(dir / "id", particles.id, o);
    writeVectorField(dir / "mirror", particles.mirror, o);
}

ParticleSet readParticles(const std::filesystem::path& dir) {
    if (!std::filesystem::is_directory(dir)) {
        throw InputError(dir.string(), 0, "", "no particle directory");
    }
    ParticleSet ps;
    const ParsedField pos = parseField(dir / "positions", FieldClass::vector);
    const std::size_t n = pos.count;
    ps.position = toVectors(pos.real);
    // The first non-zero z of each vector field, reported once kind and id are known.
    struct ZError {
        std::filesystem::path file;
        std::size_t index = std::string::npos;
        double z = 0;
    };
    std::vector<ZError> zErrors;
    const auto noteZ = [&](const std::filesystem::path& file, const ParsedField& f) {
        const std::size_t i = firstNonZeroZ(f.real);
        if (i != std::string::npos) {
            zErrors.push_back({file, i, f.real[3 * i + 2]});
        }
    };
    noteZ(dir / "positions", pos);
    // The other fields hold as many values as positions: a uniform list N{v} with a
    // larger N is refused before it is allocated.
    const std::string limitWhat = "the " + std::to_string(n) + " values of " +
                                  (dir / "positions").string();

    const auto vectorField = [&](const char* name) {
        const ParsedField f = parseField(dir / name, FieldClass::vector, false, n, limitWhat);
        checkCount(dir / name, f, n);
        noteZ(dir / name, f);
        return toVectors(f.real);
    };
    const auto scalarField = [&](const char* name) {
        ParsedField f = parseField(dir / name, FieldClass::scalar, false, n, limitWhat);
        checkCount(dir / name, f, n);
        return std::move(f.real);
    };
    ps.velocity = vectorField("U");
    ps.rho = scalarField("rho");
    ps.p = scalarField("p");
    ps.mass = scalarField("mass");

    {
        const auto file = dir / "kind";
        const ParsedField f = parseField(file, FieldClass::label, true, n, limitWhat);
        checkCount(file, f, n);
        ps.kind.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            const Label k = f.label[i];
            if (k < 0 || k > 3) {
                throw InputError(file.string(), f.valueLines.empty() ? 0 : f.valueLines[i], "",
                                 "value " + std::to_string(i) + " is " + std::to_string(k) +
                                     ": a kind is 0 (fluid), 1 (wall), 2 (inlet) or 3 (outlet)");
            }
            ps.kind[i] = static_cast<ParticleKind>(k);
        }
    }
    {
        const auto file = dir / "id";
        ParsedField f = parseField(file, FieldClass::label, true, n, limitWhat);
        checkCount(file, f, n);
        std::unordered_map<Label, std::size_t> seen;
        seen.reserve(n);
        for (std::size_t i = 0; i < n; ++i) {
            const auto [it, inserted] = seen.emplace(f.label[i], i);
            if (!inserted) {
                throw InputError(file.string(), f.valueLines.empty() ? 0 : f.valueLines[i], "",
                                 "duplicate id " + std::to_string(f.label[i]) + " (values " +
                                     std::to_string(it->second) + " and " + std::to_string(i) +
                                     ")");
            }
        }
        ps.id = std::move(f.label);
    }
    if (std::filesystem::exists(dir / "mirror")) {
        ps.mirror = vectorField("mirror");
    } else {
        ps.mirror.assign(n, Vector2::Zero());
    }
    for (const ZError& e : zErrors) {
        const std::size_t i = e.index;
        throw InputError(e.file.string(), fieldValueLine(e.file, i), "",
                         zMessage(i, "particle " + std::to_string(i) + " (id " +
                                         std::to_string(ps.id[i]) + ", " +
                                         kindName(static_cast<Label>(ps.kind[i])) + ")",
                                  e.z));
    }
    return ps;
}

} // namespace wcsph::io
