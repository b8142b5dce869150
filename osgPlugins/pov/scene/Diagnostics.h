// SPDX-License-Identifier: MIT
#pragma once

#include "SourceManager.h"

#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace osgPov::scene
{

enum class Severity
{
    Note,
    Warning,
    Error,
    Fatal
};

/// One message about the input, with where it arose and the include/macro trail that led there.
struct Diagnostic
{
    Severity severity = Severity::Error;
    SourceLoc loc;
    std::string message;
    std::vector<SourceLoc> trail;
};

/// Receives diagnostics from every layer (parser, builder, plugin).
class DiagnosticSink
{
public:
    virtual ~DiagnosticSink() = default;
    virtual void report(const Diagnostic& diagnostic) = 0;
};

/// Keeps every diagnostic; counts errors. Used by tests and by the plugin to build its result.
class CollectingSink : public DiagnosticSink
{
public:
    void report(const Diagnostic& diagnostic) override;

    const std::vector<Diagnostic>& diagnostics() const { return _diagnostics; }
    bool hasErrors() const { return _errorCount > 0; }
    std::size_t errorCount() const { return _errorCount; }
    /// The first error or fatal diagnostic; nullptr when there is none.
    const Diagnostic* firstError() const;

private:
    std::vector<Diagnostic> _diagnostics;
    std::size_t _errorCount = 0;
};

/// Thrown for errors that cannot be recovered from; caught only at layer entry points.
class FatalError : public std::runtime_error
{
public:
    explicit FatalError(Diagnostic diagnostic)
        : std::runtime_error(diagnostic.message), _diagnostic(std::move(diagnostic))
    {
    }
    const Diagnostic& diagnostic() const { return _diagnostic; }

private:
    Diagnostic _diagnostic;
};

/// GCC style: "file:line:column: error: message", then one "note: included from" line per trail
/// entry.
std::string formatDiagnostic(const SourceManager& sources, const Diagnostic& diagnostic);

const char* severityName(Severity severity);

} // namespace osgPov::scene
