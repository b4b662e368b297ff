/// \file FieldWriter.cpp
/// \brief Writing one particle field file, ascii or binary, OpenFOAM's lagrangian layout.

#include "io/fields/FieldFile.hpp"
#include "io/fields/ParticleFields.hpp"

#include "core/Error.hpp"
#include "io/dictionary/Dictionary.hpp"

#include <fstream>
#include <iomanip>

namespace wcsph::io {

namespace {

using detail::FieldClass;

constexpr const char* kFooter =
    "// ************************************************************************* //\n";

/// Header, "N\n(", the values, ")" and the footer. Binary writes the 'bytes' at 'data' in one
/// go; ascii calls writeOne(os, i) for each of the n values, one per line. The stream has a
/// large buffer of its own: the values are written one by one.
template <class WriteOne>
void writeField(const std::filesystem::path& file, FieldClass cls, const FieldWriteOptions& opt,
                std::size_t n, const void* data, std::size_t bytes, WriteOne writeOne) {
    const bool binary = opt.format == WriteFormat::binary;
    std::vector<char> buffer(1 << 20);
    std::ofstream os;
    os.rdbuf()->pubsetbuf(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    os.open(file, std::ios::binary | std::ios::trunc);
    if (!os) {
        throw Error(file.string() + ": cannot open file for writing");
    }
    // 'arch' as OpenFOAM writes it on binary files: readers learn the label and scalar size.
    os << foamFileHeader(writeFormatName(opt.format), detail::className(cls), opt.location,
                         file.filename().string(), binary ? detail::kArch : "");
    os << n << "\n(";
    if (binary) {
        os.write(static_cast<const char*>(data), static_cast<std::streamsize>(bytes));
    } else {
        os << "\n" << std::setprecision(opt.precision);
        for (std::size_t i = 0; i < n; ++i) {
            writeOne(os, i);
        }
    }
    os << ")\n\n\n" << kFooter;
    os.close();
    if (!os) {
        throw Error(file.string() + ": error while writing the file (disk full?)");
    }
}

} // namespace

void writeScalarField(const std::filesystem::path& file, const std::vector<Scalar>& v,
                      const FieldWriteOptions& opt) {
    writeField(file, FieldClass::scalar, opt, v.size(), v.data(), v.size() * sizeof(Scalar),
               [&](std::ostream& os, std::size_t i) { os << v[i] << '\n'; });
}

void writeVectorField(const std::filesystem::path& file, const std::vector<Vector2>& v,
                      const FieldWriteOptions& opt) {
    // Three components (z = 0) so that OpenFOAM tools read the file.
    std::vector<double> xyz;
    if (opt.format == WriteFormat::binary) {
        xyz.assign(3 * v.size(), 0.0);
        for (std::size_t i = 0; i < v.size(); ++i) {
            xyz[3 * i] = v[i].x();
            xyz[3 * i + 1] = v[i].y();
        }
    }
    writeField(file, FieldClass::vector, opt, v.size(), xyz.data(), xyz.size() * sizeof(double),
               [&](std::ostream& os, std::size_t i) {
                   os << '(' << v[i].x() << ' ' << v[i].y() << " 0)\n";
               });
}

void writeLabelField(const std::filesystem::path& file, const std::vector<Label>& v,
                     const FieldWriteOptions& opt) {
    writeField(file, FieldClass::label, opt, v.size(), v.data(), v.size() * sizeof(Label),
               [&](std::ostream& os, std::size_t i) { os << v[i] << '\n'; });
}

} // namespace wcsph::io
