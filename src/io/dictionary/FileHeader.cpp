/// \file FileHeader.cpp
/// \brief The FoamFile header: written for the files the tools write, read on its own for
/// files whose body is not a dictionary (field files).

#include "io/dictionary/Parser.hpp"

namespace wcsph::io {

Dictionary Dictionary::parseHeader(const std::string& text, const std::string& fileName,
                                   std::size_t& bodyOffset) {
    detail::Lexer lex(text, fileName);
    const detail::Token first = lex.next();
    if (first.type != detail::TokenType::Word || first.text != "FoamFile") {
        throw InputError(fileName, first.line, "",
                         "missing FoamFile header (found " + first.quoted() + ")");
    }
    const detail::Token open = lex.next();
    if (!open.isPunct('{')) {
        throw InputError(fileName, open.line, "FoamFile", "expected '{' after FoamFile");
    }
    Dictionary header(fileName);
    header.impl_->scope = "FoamFile";
    header.impl_->line = first.line;
    header.impl_->tree.data().line = first.line;
    detail::Context ctx = detail::makeContext(fileName);
    detail::Parser parser(ctx, lex, -1);
    detail::Scopes scopes{&header.impl_->tree};
    // parseEntries consumes the closing '}' and reads no further: the body may be binary.
    parser.parseEntries(header.impl_->tree, scopes, 1, open.line, "FoamFile");
    bodyOffset = lex.consumedEnd();
    return header;
}

std::string foamFileHeader(const std::string& format, const std::string& cls,
                           const std::string& location, const std::string& object,
                           const std::string& arch) {
    std::string s;
    s += "/*--------------------------------*- C++ -*----------------------------------*\\\n";
    s += "  =========                 |\n";
    s += "  \\\\      /  F ield         | wcsphFoam: weakly-compressible SPH\n";
    s += "   \\\\    /   O peration     | for free-surface open-channel flow\n";
    s += "    \\\\  /    A nd           |\n";
    s += "     \\\\/     M anipulation  |\n";
    s += "\\*---------------------------------------------------------------------------*/\n";
    s += "FoamFile\n{\n";
    s += "    version     2.0;\n";
    s += "    format      " + format + ";\n";
    if (!arch.empty()) {
        s += "    arch        " + detail::quoteString(arch) + ";\n";
    }
    s += "    class       " + cls + ";\n";
    if (!location.empty()) {
        const bool quoted = location.size() >= 2 && location.front() == '"' &&
                            location.back() == '"';
        s += "    location    " + (quoted ? location : detail::quoteString(location)) + ";\n";
    }
    s += "    object      " + object + ";\n";
    s += "}\n";
    s += "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n\n";
    return s;
}

} // namespace wcsph::io
