// SPDX-License-Identifier: MIT
#include "Diagnostics.h"

#include <sstream>

namespace osgPov::scene
{

void CollectingSink::report(const Diagnostic& diagnostic)
{
    if (diagnostic.severity == Severity::Error || diagnostic.severity == Severity::Fatal)
    {
        ++_errorCount;
    }
    _diagnostics.push_back(diagnostic);
}

const Diagnostic* CollectingSink::firstError() const
{
    for (const Diagnostic& d : _diagnostics)
    {
        if (d.severity == Severity::Error || d.severity == Severity::Fatal)
        {
            return &d;
        }
    }
    return nullptr;
}

const char* severityName(Severity severity)
{
    switch (severity)
    {
    case Severity::Note:
        return "note";
    case Severity::Warning:
        return "warning";
    case Severity::Error:
        return "error";
    case Severity::Fatal:
        return "fatal error";
    }
    return "error";
}

namespace
{
void appendPlace(std::ostringstream& out, const SourceManager& sources, const SourceLoc& loc)
{
    if (loc.valid())
    {
        out << sources.name(loc.fileId) << ':' << loc.line << ':' << loc.column << ": ";
    }
}
} // namespace

std::string formatDiagnostic(const SourceManager& sources, const Diagnostic& diagnostic)
{
    std::ostringstream out;
    appendPlace(out, sources, diagnostic.loc);
    out << severityName(diagnostic.severity) << ": " << diagnostic.message;
    for (const SourceLoc& from : diagnostic.trail)
    {
        out << '\n';
        appendPlace(out, sources, from);
        out << "note: from here";
    }
    return out.str();
}

} // namespace osgPov::scene
