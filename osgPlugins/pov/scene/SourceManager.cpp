// SPDX-License-Identifier: MIT
#include "SourceManager.h"

#include <fstream>
#include <sstream>

namespace osgPov::scene
{

std::optional<std::uint32_t> SourceManager::loadFile(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
    {
        return std::nullopt;
    }
    std::ostringstream text;
    text << in.rdbuf();
    return addVirtualFile(path, text.str());
}

std::uint32_t SourceManager::addVirtualFile(const std::string& name, std::string text)
{
    _files.push_back(File{name, std::move(text)});
    return static_cast<std::uint32_t>(_files.size()); // ids start at 1; 0 is "no place"
}

const std::string& SourceManager::name(std::uint32_t fileId) const
{
    static const std::string unknown = "<unknown>";
    return fileId == 0 || fileId > _files.size() ? unknown : _files[fileId - 1].name;
}

std::string_view SourceManager::keep(std::string text)
{
    _kept.push_back(std::move(text));
    return _kept.back();
}

const std::string& SourceManager::text(std::uint32_t fileId) const
{
    static const std::string empty;
    return fileId == 0 || fileId > _files.size() ? empty : _files[fileId - 1].text;
}

} // namespace osgPov::scene
