// SPDX-License-Identifier: MIT
// osgdb_pov: reads POV-Ray scenes (.pov, .inc) into OSG graphs that shade as POV-Ray does.
// A thin shell: options, sdl::parse, builder::SceneBuilder, diagnostics into a ReadResult.

#include "OptionKeys.h"
#include "ReadOptions.h"
#include "builder/SceneBuilder.h"
#include "sdl/Parse.h"
#include "writer/SceneExport.h"

#include <osg/Notify>
#include <osgDB/FileNameUtils>
#include <osgDB/FileUtils>
#include <osgDB/WriteFile>
#include <osgDB/Registry>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

namespace
{

using namespace osgPov;

/// Sends warnings and notes to OSG's notify stream; keeps the first error for the ReadResult.
class NotifySink : public scene::DiagnosticSink
{
public:
    explicit NotifySink(const scene::SourceManager& sources) : _sources(sources) {}
    void report(const scene::Diagnostic& d) override
    {
        const std::string text = scene::formatDiagnostic(_sources, d);
        if (d.severity == scene::Severity::Error || d.severity == scene::Severity::Fatal)
        {
            if (firstError.empty())
            {
                firstError = text;
            }
            OSG_WARN << text << std::endl;
        }
        else
        {
            OSG_NOTICE << text << std::endl;
        }
    }
    std::string firstError;

private:
    const scene::SourceManager& _sources;
};

class ReaderWriterPOV : public osgDB::ReaderWriter
{
public:
    ReaderWriterPOV()
    {
        supportsExtension("pov", "POV-Ray scene");
        supportsExtension("inc", "POV-Ray include file");
        supportsOption("library_path=<dir>",
                       "Folder searched for #include (POV-Ray +L); repeatable");
        supportsOption("declare=<name>=<value>",
                       "Declare a float before the scene runs; repeatable");
        supportsOption("limit=<name>=<value>",
                       "Raise a parse limit: loop_iterations, macro_depth, include_depth, "
                       "array_elements, parse_seconds");
        supportsOption("image_width=<n>", "Value of image_width (default 320)");
        supportsOption("image_height=<n>", "Value of image_height (default 240)");
        supportsOption("sphere_segments=<n>",
                       "Sphere tessellation around the equator (default 96)");
        supportsOption("sphere_impostors=<on|off>",
                       "Spheres as ray-cast boxes, exact per pixel (default on), or meshes");
        supportsOption("tessellation_tolerance=<px>",
                       "How far a curved silhouette may lie off the true curve, in pixels "
                       "(default 0.01)");
        supportsOption("projection_texels=<n>",
                       "Cube texels across the angle between two pixels' rays of a fisheye, "
                       "panoramic, cylinder, spherical, omnimax or ultra_wide_angle camera "
                       "(default 2)");
        supportsOption("csg_seconds=<s>",
                       "Time limit of the CSG booleans of one scene (default 30)");
        supportsOption("media_steps=<n>",
                       "Steps of each pixel's march through a media container (default 64)");
        supportsOption("shadows=<on|off>", "Shadow maps for every light that casts shadows "
                                           "(default on)");
        supportsOption("shadow_map_size=<n>",
                       "Largest edge of one shadow map in texels (default 2048)");
        supportsOption("shadow_area_samples=<n>",
                       "Area lights up to n samples get one map per sample (default 64)");
        supportsOption("radiosity_probes=<n>",
                       "Radiosity gathers light at up to n points, 1 to 8 (default 8)");
        supportsOption("shadow_area_method=<grid|filtered>",
                       "Larger area lights: a coarser grid of maps, or one map with soft "
                       "filtering (default grid)");
        supportsOption("camera=<ex,ey,ez,cx,cy,cz,ux,uy,uz[,fovy]>",
                       "Writer: a look-at camera for a graph that has none of its own, in the "
                       "graph's coordinates (fovy in degrees, default 30)");
        supportsOption("split", "Writer: the objects into NAME_geometry.inc, camera and lights "
                                "into NAME.pov, which includes it");
        supportsOption("view_only", "Writer: as split, but an existing NAME_geometry.inc is "
                                    "kept (re-exporting a view rewrites only NAME.pov)");
        supportsOption("copy_images", "Writer: copy image maps' files beside the scene");
    }

    const char* className() const override { return "POV-Ray scene reader/writer (osgPov)"; }

    ReadResult readObject(const std::string& file, const Options* options) const override
    {
        return readNode(file, options);
    }

    ReadResult readObject(std::istream& in, const Options* options) const override
    {
        return readNode(in, options);
    }

    ReadResult readNode(const std::string& file, const Options* options) const override
    {
        if (!acceptsExtension(osgDB::getLowerCaseFileExtension(file)))
        {
            return ReadResult::FILE_NOT_HANDLED;
        }
        const std::string path = osgDB::findDataFile(file, options);
        if (path.empty())
        {
            return ReadResult::FILE_NOT_FOUND;
        }
        // The scene's own folder is searched first for #include.
        osg::ref_ptr<Options> local = options ? options->cloneOptions() : new Options;
        local->getDatabasePathList().push_front(osgDB::getFilePath(path));

        scene::SourceManager sources;
        const std::optional<std::uint32_t> fileId = sources.loadFile(path);
        if (!fileId)
        {
            return ReadResult(ReadResult::ERROR_IN_READING_FILE);
        }
        return readScene(*fileId, sources, local.get());
    }

    ReadResult readNode(std::istream& in, const Options* options) const override
    {
        scene::SourceManager sources;
        std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        const std::uint32_t fileId = sources.addVirtualFile("<stream>", std::move(text));
        return readScene(fileId, sources, options);
    }

    WriteResult writeNode(const osg::Node& node, const std::string& file,
                          const Options* options) const override
    {
        if (!acceptsExtension(osgDB::getLowerCaseFileExtension(file)))
        {
            return WriteResult::FILE_NOT_HANDLED;
        }
        const writer::WriteOptions writeOptions = writer::parseWriteOptions(options);
        if (!writeOptions.errors.empty())
        {
            return WriteResult("osgdb_pov: " + writeOptions.errors.front());
        }
        const std::string include = osgDB::getStrippedName(file) + "_geometry.inc";
        const writer::SceneText text =
            writer::exportScene(node, writeOptions, include, osgDB::getStrippedName(file));
        reportWarnings(text.warnings);
        const std::string folder = osgDB::getFilePath(file);
        const auto beside = [&](const std::string& name)
        { return folder.empty() ? name : osgDB::concatPaths(folder, name); };
        if (!writeFile(file, text.main))
        {
            return WriteResult(WriteResult::ERROR_IN_WRITING_FILE);
        }
        const std::string includePath = beside(include);
        if (writeOptions.split && !(writeOptions.viewOnly && osgDB::fileExists(includePath)) &&
            !writeFile(includePath, text.geometry))
        {
            return WriteResult(WriteResult::ERROR_IN_WRITING_FILE);
        }
        for (const auto& [name, picture] : text.images)
        {
            if (!osgDB::writeImageFile(*picture, beside(name)))
            {
                return WriteResult("osgdb_pov: cannot write the image map " + beside(name));
            }
        }
        for (const auto& [from, to] : text.imageCopies)
        {
            std::error_code same;
            if (std::filesystem::equivalent(from, beside(to), same))
            {
                continue; // already beside the scene
            }
            if (osgDB::copyFile(from, beside(to)) != osgDB::COPY_FILE_OK)
            {
                return WriteResult("osgdb_pov: cannot copy the image " + from);
            }
        }
        return WriteResult::FILE_SAVED;
    }

    WriteResult writeNode(const osg::Node& node, std::ostream& out,
                          const Options* options) const override
    {
        writer::WriteOptions writeOptions = writer::parseWriteOptions(options);
        if (!writeOptions.errors.empty())
        {
            return WriteResult("osgdb_pov: " + writeOptions.errors.front());
        }
        writeOptions.split = false; // one stream holds one file
        writeOptions.copyImages = false;
        const writer::SceneText text = writer::exportScene(node, writeOptions, {});
        reportWarnings(text.warnings);
        out << text.main;
        return out ? WriteResult::FILE_SAVED : WriteResult::ERROR_IN_WRITING_FILE;
    }

private:
    static void reportWarnings(const std::vector<std::string>& warnings)
    {
        for (const std::string& w : warnings)
        {
            OSG_NOTICE << "osgdb_pov: warning: not written exactly: " << w << std::endl;
        }
    }

    static bool writeFile(const std::string& path, const std::string& text)
    {
        std::ofstream out(path, std::ios::binary);
        out << text;
        return static_cast<bool>(out);
    }

    ReadResult readScene(std::uint32_t fileId, scene::SourceManager& sources,
                         const Options* options) const
    {
        NotifySink sink(sources);
        const ReadOptions readOptions = parseReadOptions(options, sink);
        scene::SceneCollector collector;
        if (!sdl::parse(fileId, readOptions.parse, sources, sink, collector))
        {
            return ReadResult(sink.firstError.empty() ? "osgdb_pov: parse failed"
                                                      : sink.firstError);
        }
        builder::SceneBuilder builder(readOptions.build, sink);
        builder::BuildResult built = builder.build(collector.scene());
        return ReadResult(built.root.get());
    }
};

} // namespace

REGISTER_OSGPLUGIN(pov, ReaderWriterPOV)
