// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <string_view>
#include <string>
#include <vector>

namespace osgPov::scene
{

/// A place in a source text: file, 1-based line and column. Trivially copyable; never dangles,
/// since the SourceManager owns the names. fileId 0 means "no place" (built-in or generated).
struct SourceLoc
{
    std::uint32_t fileId = 0;
    std::uint32_t line = 0;
    std::uint32_t column = 0;

    bool valid() const { return fileId != 0; }
};

/// Owns the name and text of every file a parse reads, so tokens and diagnostics can refer to
/// them by id for as long as the manager lives.
class SourceManager
{
public:
    /// Reads a file from disk; returns its id, or nullopt when it cannot be read.
    std::optional<std::uint32_t> loadFile(const std::string& path);
    /// Registers an in-memory text under a name (streams, tests).
    std::uint32_t addVirtualFile(const std::string& name, std::string text);

    const std::string& name(std::uint32_t fileId) const;
    const std::string& text(std::uint32_t fileId) const;
    /// Keeps `text` for as long as the manager lives and returns a view of it (string
    /// literals whose escapes made them differ from their source text).
    std::string_view keep(std::string text);

private:
    struct File
    {
        std::string name;
        std::string text;
    };
    std::vector<File> _files;
    std::deque<std::string> _kept; // a deque never moves its elements
};

} // namespace osgPov::scene
