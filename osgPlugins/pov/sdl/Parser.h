// SPDX-License-Identifier: MIT
#pragma once

#include "ParseOptions.h"
#include "SymbolTable.h"
#include "FloatCache.h"
#include "TokenStream.h"
#include "UserFunction.h"
#include "Value.h"
#include "scene/Diagnostics.h"
#include "scene/ImageMap.h"
#include "scene/SceneSink.h"

#include <chrono>
#include <initializer_list>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace osgPov::sdl
{

/// The SDL interpreter: runs directives as it reads and hands finished items to a SceneSink.
/// One function per grammar production, named after it, its syntax in the comment above.
/// Errors throw scene::FatalError, caught by sdl::parse*() (Parse.h).
class Parser
{
public:
    Parser(scene::SourceManager& sources, scene::DiagnosticSink& diagnostics,
           scene::SceneSink& sink, const ParseOptions& options);

    /// Parses the whole file; throws scene::FatalError on the first error.
    void parseFile(std::uint32_t fileId);

private:
    // Token access: every fetch first runs pending '#' directives, as POV-Ray does.
    const Token& peek();
    /// The next token, consumed; valid for the whole parse (see TokenStream::next()).
    const Token& next();
    bool accept(TokenKind kind);
    bool accept(Keyword keyword);
    Token expect(TokenKind kind, const char* what);
    [[noreturn]] void fail(const scene::SourceLoc& loc, const std::string& message);
    [[noreturn]] void unexpected(const Token& token, const std::string& context);
    void warn(const scene::SourceLoc& loc, const std::string& message);

    // Statements (ParserStatements.cpp)
    void parseStatement();
    void parseCamera();
    /// camera { ... } after the word: typed parts returned, the rest added to `untyped`.
    scene::Camera parseCameraBlock(scene::GenericItem& untyped);
    std::shared_ptr<const scene::MeshCamera> parseMeshCamera();
    scene::RadiositySettings radiositySettings(const scene::GenericEntry& entry,
                                               const scene::SourceLoc& loc);
    void parseLightSource();
    ItemRef parseLightSourceStatement(bool declaring);
    void parseAreaLight(scene::LightSource& light);
    void parseGlobalSettings();
    void parseBackground();
    void parseSkySphere();
    /// `sky_sphere { ... }`: the typed sky, or none when a part has no typed form (the block
    /// is then kept whole in `untyped`).
    std::optional<scene::SkySphere> parseSkySphereBlock(ItemRef& untyped);
    void parseFog();
    /// Whether `token` names a declared vector or colour.
    bool declaresVector(const Token& token);

    // Directives (ParserDirectives.cpp)
    void runDirective();
    /// Directives and macro calls run wherever they appear, except at the level of the directive
    /// being read: there a '#' ends its expression (`#declare A = 1 #end`), a macro name is
    /// expanded only where a value starts, and looking past the item it declares runs nothing.
    /// Inside a macro called there, or inside the braces of an item
    /// (`#declare U = union { #local ... }`), they run again.
    bool directivesAllowed() const;
    void parseVersionDirective();
    void parseDeclareDirective(bool local);
    /// What #declare, macro arguments and array elements hold: an expression (identifiers of any
    /// kind included) or an item such as a texture or an object.
    Value parseDeclarableValue();
    void parseUndefDirective();
    void parseIncludeDirective(const Token& hash);
    void parseMessageDirective(const Token& hash, const Token& word);
    void parseDefaultDirective();
    /// `name` searched from the folder of file `fromFile` on (see parseIncludeDirective).
    std::string findIncludeFile(const std::string& name, std::uint32_t fromFile) const;
    void onFramePopped(TokenStream::FrameKind kind);
    void checkParseTime(const scene::SourceLoc& loc);

    // Control flow (ParserControl.cpp): #if #ifdef #ifndef #elseif #else #end #while #for
    // #switch #case #range #break
    struct Control
    {
        enum class Kind
        {
            If,
            While,
            For,
            Switch
        };
        Kind kind = Kind::If;
        std::size_t frameDepth = 0;
        std::size_t resumeAt = 0; ///< #while: its condition; #for: its body
        std::string forName;
        double forEnd = 0.0;
        double forStep = 1.0;
        double switchValue = 0.0;
        std::size_t iterations = 0;
        scene::SourceLoc loc;
    };
    void parseIfDirective(const Token& hash);
    void parseIfdefDirective(const Token& hash, bool wantDefined);
    void parseElseDirective(const Token& hash, const Token& word);
    void parseEndDirective(const Token& hash);
    void parseWhileDirective(const Token& hash);
    void parseForDirective(const Token& hash);
    void parseSwitchDirective(const Token& hash);
    void parseCaseDirective(const Token& hash, const Token& word);
    void parseBreakDirective(const Token& hash);
    bool parseCondition(const char* directive);
    /// `( FLOAT )` after #if, #while, #switch, #case: the parentheses end it.
    double parseDirectiveFloat(const char* directive);
    /// Takes the branch of an #if whose condition held, or skips to the next #elseif, #else or
    /// #end that decides.
    void enterIfBranch(bool condition, const scene::SourceLoc& loc);
    /// Skips tokens of the current frame up to the directive, among `stops`, that closes
    /// `levels` open blocks (1: the block we are in), and consumes it; returns its keyword.
    std::string skipToDirective(std::initializer_list<const char*> stops, int levels,
                                const scene::SourceLoc& from, const char* what);
    /// Finds and enters the first #case/#range/#else of the open #switch that matches.
    void seekSwitchClause();
    Control& openControl(Control::Kind kind, const scene::SourceLoc& loc);

    // Cached float expressions (ParserFunctions.cpp; see FloatCache.h)
    /// The float expression that starts at the next token, from the cache, the tokens
    /// consumed; nullopt when it does not qualify (nothing consumed).
    std::optional<double> cachedFloat();
    FloatCache _floatCache;

    // User functions (ParserFunctions.cpp): `F(a, b)` of a declared function { ... }
    /// The code of a declared function item (compiled once, with the functions it calls);
    /// nullptr when it cannot be compiled (with `why` set: a kind not supported yet, an error
    /// in its body, a function that calls itself).
    std::shared_ptr<const scene::FunctionCode> compiledFunction(const ItemRef& item,
                                                                std::string& why);
    /// The same, not cached: for a function written in place (an isosurface's).
    std::shared_ptr<const scene::FunctionCode> compileFunction(const scene::GenericItem& item,
                                                               std::string& why);
    /// After the name of a declared function: '(' ARGUMENTS ')', evaluated.
    Value parseUserFunctionCall(const Token& name, const ItemRef& item);
    /// A compiled function, and the noise generator it was compiled with (f_noise3d reads it).
    struct CompiledFunction
    {
        ItemRef item;
        std::shared_ptr<const scene::FunctionCode> code;
        int noiseGenerator = 2;
    };
    /// Keyed by the item, which each entry keeps alive: a function written in a macro's
    /// argument lives only for that call, and a later one at the same address is another.
    std::map<const scene::GenericItem*, CompiledFunction> _functions;
    /// The functions being compiled now: one met again calls itself.
    std::vector<const scene::GenericItem*> _compiling;

    // Files (ParserFiles.cpp): #fopen #read #write #fclose, sandboxed
    struct OpenFile
    {
        std::string path;
        bool reading = false;
        std::shared_ptr<const std::vector<Token>> tokens; ///< what #read reads
        std::size_t index = 0;
    };
    void parseFopenDirective(const Token& hash);
    void parseFcloseDirective();
    void parseReadDirective(const Token& hash);
    void parseWriteDirective();
    /// The text of `name` for #fopen read: the sandbox's version, or a file inside the scene's
    /// folder or a library path. False when there is none or it lies elsewhere.
    bool readableFile(const std::string& name, std::uint32_t fromFile, std::string& text) const;
    OpenFile& openFile(const Token& handle);
    Value readFileValue(OpenFile& file, const scene::SourceLoc& loc);

    // Identifiers: plain values, array elements, macro calls (ParserMacros.cpp)
    /// The value of identifier `name` (already consumed) in an expression; a macro call
    /// substitutes the macro's body and parses the expression it makes.
    Value parseIdentifierValue(const Token& name);
    struct Macro
    {
        struct Parameter
        {
            std::string name;
            bool optional = false;
        };
        std::vector<Parameter> parameters;
        std::shared_ptr<const std::vector<Token>> tokens;
        std::size_t bodyBegin = 0;
        std::size_t bodyEnd = 0; ///< the '#' of the macro's #end
        scene::SourceLoc loc;
    };
    void parseMacroDirective(const Token& hash);
    /// At a macro name followed by '(': reads the arguments and enters the body.
    void invokeMacro();
    void invokeMacroAfterName(const Token& name);
    bool isMacroCall();
    /// `array[N]...[M] [{ ... }]` after #declare NAME =.
    Value parseArrayLiteral();
    void parseArrayInitializer(ArrayValue& array, std::size_t dimension, std::size_t& next);
    /// `[i][j]...`: the flat element index into `array`.
    std::size_t parseArrayIndex(const ArrayValue& array);

    // Generic statements (ParserGeneric.cpp): everything without a typed scene model yet
    /// After '#declare NAME =' when no expression starts: pigment, finish, texture, an object,
    /// or any other declarable item.
    Value parseItemForDeclare();
    /// union, mesh2, fog, ...: a statement kept generically (also any object keyword).
    bool startsGenericStatement(const Token& token);
    void parseGenericStatement();
    /// The word that begins a block entry at `token` (a keyword that starts no expression);
    /// "" when it begins none.
    std::string genericWord(const Token& token);
    /// WORD '{' ENTRIES '}' or function(...) { TEXT }, the WORD already read.
    scene::GenericItemRef parseGenericBlock(const Token& word);
    /// `density { [DENSITY_ID] PIGMENT_BODY }` after its word: a media's density, typed as a
    /// pigment (its colour is the density), kept as a "density" item whose one entry holds it.
    scene::GenericItemRef parseDensityBlock(const Token& word);
    /// A density's body up to `closer` (consumed): a declared density first, then what a
    /// pigment holds, with `density_map` for `pigment_map`.
    scene::Pigment parseDensityBody(TokenKind closer, const Token& open);
    void parseGenericEntries(scene::GenericItem& item, TokenKind close, const Token& open);
    void parseGenericEntry(scene::GenericItem& item);
    void parseMatrixValues(scene::GenericEntry& entry);
    void parseFunctionBody(scene::GenericItem& item);
    bool startsGenericValue(const Token& token);
    scene::GenericValue parseGenericValue();
    scene::GenericValue toGenericValue(const Value& value, const scene::SourceLoc& loc);
    // ... and their use by objects and typed statements (ParserObjects.cpp, ParserStatements.cpp)
    /// Any object (a scene::Object, an UnrenderedShape for shapes without a typed form), or
    /// an ItemRef for the other generic statements (fog, sky_sphere, ...).
    Value parseObject();
    /// object { (IDENTIFIER | OBJECT) OBJECT_MODIFIERS }
    Value parseObjectReference();
    /// union, merge, intersection, difference { OBJECT... OBJECT_MODIFIERS }
    Value parseCsg();
    /// One modifier: typed ones edit `object`, the others are kept, in order, in `untyped`.
    /// False when the next token starts none.
    bool parseObjectModifier(scene::Object& object, scene::GenericItem& untyped);
    /// Appends `untyped`'s entries to object.unrendered.
    void addUntypedModifiers(scene::Object& object, scene::GenericItem untyped);
    /// Hands a parsed object statement to the sink.
    void emitObject(const Value& object);
    /// The lights inside a CSG tree (POV-Ray moves them with it): sent to the scene, moved by
    /// the transforms above them (`toWorld`: the CSG's parent's); the tree returned holds their
    /// looks_like objects in their place.
    scene::Object liftLights(const scene::Object& object, const scene::Transform& toWorld);
    /// A declared light's item (light and looks_like) sent to the scene.
    void addDeclaredLight(const scene::GenericItem& item, const scene::Transform& toWorld);
    /// An entry of a typed statement that has no typed form yet, when `token` begins one of
    /// `words`: parsed into `untyped`; false otherwise.
    bool parseUntypedEntry(const Token& token, scene::GenericItem& untyped,
                           std::initializer_list<std::string_view> words);
    void emitUntyped(scene::GenericItem untyped);

    // Objects (ParserObjects.cpp, ParserShapes.cpp)
    bool startsObject(const Token& token) const;
    void parseObjectStatement();
    /// OBJECT_MODIFIERS up to and including the object's '}'.
    void parseObjectModifiers(scene::Object& object);
    bool parseTransform(scene::Transform& transform);
    /// After `transform`: a block or a declared transform.
    scene::Transform parseTransformBlock();
    scene::Transform declaredTransform(const Token& name);
    static bool transformFromGeneric(const scene::GenericItem& item, scene::Transform& out,
                                     std::string& error);
    scene::Object parseShapeParameters();
    scene::Sphere parseSphere();
    scene::Box parseBox();
    scene::Plane parsePlane();
    scene::Cylinder parseCylinder(const Token& keyword);
    scene::Cone parseCone(const Token& keyword);
    scene::Torus parseTorus();
    scene::Shape parseOvus(const Token& keyword);
    scene::Disc parseDisc();
    scene::Polynomial parsePolynomial(const Token& keyword);
    Value parseBlob();
    scene::Lathe parseLathe();
    scene::Prism parsePrism(const Token& keyword);
    scene::Sor parseSor();
    scene::Isosurface parseIsosurface();
    scene::Container parseContainer();
    scene::Parametric parseParametric();
    scene::SphereSweep parseSphereSweep();
    scene::HeightField parseHeightField();
    scene::JuliaFractal parseJuliaFractal();
    scene::Mesh parseBicubicPatch();
    scene::Polygon parsePolygon(const Token& keyword);
    scene::SplineType parseSplineType(scene::SplineType fallback);
    double parseCount();
    scene::Blob::Component parseBlobComponent();
    std::vector<double> parseCoefficients(const Token& keyword, int count);
    void parseObjectList(scene::Object& object, const Token& keyword);
    scene::Triangle parseTriangle(bool smooth);
    scene::Text parseText(const Token& keyword); // ParserText.cpp

    // Meshes (ParserMesh.cpp): the whole statement, modifiers included
    scene::Object parseMesh();
    scene::Object parseMesh2();
    scene::Object finishMesh(scene::Object object, std::shared_ptr<scene::MeshData> data);
    bool parseMeshTriangle(scene::MeshData& mesh);
    void parseMesh2Vectors(std::vector<glm::dvec3>& out, const char* block);
    void parseMesh2Faces(scene::MeshData& mesh);
    void parseMesh2Indices(scene::MeshData& mesh, bool hasNormals,
                           const scene::SourceLoc& facesLoc);
    std::size_t parseMeshCount(const char* block);
    void closeMeshBlock(const char* block, std::size_t count);
    std::uint32_t meshIndex(double value, std::size_t size, const scene::SourceLoc& loc,
                            const char* what);
    /// A vector of `size` plain numbers read straight from the tokens; false, consuming
    /// nothing, when they are not that simple.
    bool parseFastVector(int size, double* out);
    glm::dvec3 parseMeshVector();

    // Textures (ParserTextures.cpp)
    /// A pigment or finish block edits `base`: the object's current one, or the default.
    scene::Pigment parsePigment(const scene::Pigment& base);
    /// What a pigment block holds, after its opening `open`, up to `closer` (consumed): '}' of
    /// `pigment {`, or ']' of a pigment map's entry.
    scene::Pigment parsePigmentBody(const scene::Pigment& base, TokenKind closer,
                                    const Token& open);
    scene::Finish parseFinish(const scene::Finish& base);
    scene::Normal parseNormal(const scene::Normal& base);
    /// What a normal block holds, after its opening `open`, up to `closer` (consumed): '}' of
    /// `normal {`, or ']' of a normal map's entry.
    scene::Normal parseNormalBody(const scene::Normal& base, TokenKind closer, const Token& open);
    /// The normal a declared identifier (the token) holds; null for anything else.
    const scene::Normal* declaredNormal(const Token& t);
    std::vector<scene::NormalMapEntry> parseNormalMap(bool average);
    std::vector<scene::NormalMapEntry> parseNormalList(int size);
    std::shared_ptr<const scene::NormalPattern> typedEntry(const scene::Normal& normal,
                                                           const scene::SourceLoc& loc);
    void keepUntypedIfAnyEntryIs(scene::Normal& normal,
                                 std::unique_ptr<scene::NormalPattern>& pattern,
                                 const scene::SourceLoc& loc);
    /// Whether a list pattern word of a normal (next) is followed by normals as its entries.
    bool listOfNormalsAfterWord();
    void parseReflection(scene::Finish& finish);
    /// The rest of a `KEYWORD { ... }` block (up to its '}') kept generically after the
    /// entries `before` held, for a pattern or map without a typed form starting at `loc`.
    scene::GenericItemRef keepRestUntyped(const char* keyword, const scene::SourceLoc& loc,
                                          const scene::GenericItemRef& before, const Token& open,
                                          TokenKind closer = TokenKind::RBrace);
    scene::Texture parseTexture();
    /// The element of the array named next, where a declared T must stand in `block {}`.
    template <class T> T parseArrayElement(const char* block);
    /// A map entry's value and the optional ',' after it; in an `average`'s map of T
    /// (pigments, textures) a left-out weight is 1.
    template <class T> double parseMapEntryValue(bool average);
    /// A texture's statements up to `close` (consumed), from the default texture.
    scene::Texture parseTextureBody(TokenKind close, const Token& open);
    /// The rest of `texture { PATTERN ...` after the pattern's word: its modifiers, its
    /// texture_map and transforms, up to the '}' (consumed).
    void parseTextureMap(scene::Texture& texture, scene::PigmentPattern pattern, const Token& open);
    scene::Material parseMaterial();
    /// Lays `texture`, written on `object` after its transforms so far, on it: the first
    /// replaces the default texture, each further one is a layer on top.
    void putTexture(scene::Object& object, scene::Texture texture);
    /// Puts `layer` on top of `base` (kept untyped until layered textures render, #5).
    void addTextureLayer(scene::Texture& base, const scene::Texture& layer);
    /// Parses the entry at `at` generically into `untyped` (made for `block` when null).
    void addUntypedEntry(scene::GenericItemRef& untyped, const char* block, const Token& at);
    scene::Color parseColor();
    bool startsColor(const Token& token);

    // Pigment patterns (ParserPatterns.cpp)
    /// A typed pattern word at the next token: the pattern, its vector or list entries.
    /// False, consuming nothing, when the next token starts none.
    bool parsePatternStart(std::optional<scene::PigmentPattern>& pattern);
    /// A modifier of a typed pattern (colour map, frequency, phase, wave, brick size, mortar).
    bool parsePatternModifier(scene::PigmentPattern& pattern);
    /// warp { repeat V [offset V] [flip V] } or warp { turbulence V [octaves N] [omega F]
    /// [lambda F] } (the keyword is next) into the pattern's warps, taking the transforms
    /// written so far with it; other warps go to `untyped` (made for `block` when null).
    bool parseWarp(scene::PigmentPattern& pattern, scene::GenericItemRef& untyped,
                   const char* block);
    /// image_map { [TYPE] "file" | function W, H {...} { map_type N | once | interpolate N |
    /// gamma G | filter all F | transmit all F | filter N, F | transmit N, F | ... } } (the
    /// keyword is next).
    /// `image_map { ... }`, or with `bumpSize` `bump_map { ... bump_size F }` (the size, when
    /// written, into *bumpSize).
    /// What a material_map holds beside its picture: its textures, and per pixel the number
    /// that picks one (the palette index, else the stored red × 255, as POV-Ray reads it).
    struct MaterialMapParts
    {
        std::vector<scene::TextureRef> textures;
        std::vector<int> numbers;
    };
    /// With `material`, `material_map { ... }`: its textures and numbers into *material.
    std::shared_ptr<const scene::ImageMap> parseImageMap(double* bumpSize = nullptr,
                                                         MaterialMapParts* material = nullptr);
    /// material_map { [TYPE] "file" { map_type N | once | interpolate N | TEXTURE } } (the
    /// keyword is next): the texture's list, drawn where the picture picks each entry.
    void parseMaterialMap(scene::Texture& texture);
    /// One `filter` or `transmit` of an image map, kept until its picture is read.
    struct PaletteAssignment
    {
        bool filter = false;
        std::optional<double> entry; ///< none: `all`
        double value = 0.0;
        scene::SourceLoc loc;
        scene::SourceLoc entryLoc;
    };
    /// Gives the map its filters and transmits, in the order written: per palette entry (an
    /// error for a picture without a palette, or past its entries, as in POV-Ray), `all` to
    /// each entry of a palette or to every pixel of another picture.
    void assignFilterTransmit(scene::ImageMap& map,
                              const std::vector<PaletteAssignment>& assignments,
                              const std::string& file);
    /// An image file's kind keyword (png, jpeg, ...) if one is next, else "".
    std::string parseImageKind();
    /// The pictures read, by path and decoding.
    std::map<std::string, std::shared_ptr<const scene::RasterImage>> _images;
    /// noise_generator N (the keyword is next): 1, 2 or 3.
    int parseNoiseGenerator();
    /// slope_map { [VALUE <HEIGHT, SLOPE>] ... } (the keyword is next), at most
    /// maxSlopeMapEntries entries (the node kit's short map arrays).
    std::vector<scene::SlopeMapEntry> parseSlopeMap();
    static constexpr std::size_t maxSlopeMapEntries = 64;
    /// The most wave sources `number_of_waves` may ask for (the normal program's array).
    static constexpr int maxWaveSources = 256;
    /// crackle's own modifiers: form V, metric M, offset F, solid.
    bool parseCrackleModifier(scene::Pattern& pattern);
    /// After `slope`: V, or { [point_at] V [, LOW [, HIGH]] [altitude A [, LOW [, HIGH]]] }.
    scene::SlopeParams parseSlope();
    /// After `mandel`: ITERATIONS; after `julia`: <C>, ITERATIONS; after `magnet`: TYPE mandel
    /// ITERATIONS or TYPE julia <C>, ITERATIONS (the pattern's kind and fractal set here).
    void parseFractalStart(const Token& word, scene::Pattern& pattern);
    /// The fractal patterns' own modifiers: exponent N, interior TYPE, F, exterior TYPE, F.
    bool parseFractalModifier(scene::Pattern& pattern);
    /// pigment_map { [VALUE PIGMENT_BODY]... } (the keyword is next); `average` pattern's
    /// values are weights, 1 where left out.
    /// `pigment_map {...}`, or a density's `density_map {...}` (`density`: its entries are
    /// densities).
    std::vector<scene::PigmentMapEntry> parsePigmentMap(bool average, bool density = false);
    /// The entries of a color_map block, parsed generically (inline or declared).
    std::vector<scene::ColorMapEntry> colorMapFrom(const scene::GenericItem& map);
    bool parseColorKeyword(Vector& color);

    // Expressions (ParserExpressions.cpp)
    Value parseExpression();
    Value parseTernary(bool allowGreater);
    Value parseOr(bool allowGreater);
    Value parseAnd(bool allowGreater);
    Value parseRelational(bool allowGreater);
    Value parseAdditive();
    Value parseMultiplicative();
    Value parseUnary();
    Value parsePostfix();
    Value parsePrimary();
    /// After the '<' at `open`.
    Value parseVectorLiteral(const scene::SourceLoc& open);
    Value parseFunctionCall(const Token& name);
    double parseFloat();
    /// quartic, cubic, poly: their '<...>' holds more coefficients than a vector.
    static bool isPolynomial(const scene::GenericItem& item);
    /// A float inside '<...>', where a bare '>' closes the vector.
    double parseFloatInVector();
    glm::dvec3 parseVector3();
    Value parseVTurbulenceCall();
    bool parseOptionalBool();
    bool startsExpression(const Token& token);
    double toFloat(const Value& value, const scene::SourceLoc& loc, const char* what);
    Vector toVector(const Value& value, int size, const scene::SourceLoc& loc, const char* what);
    scene::Color toColor(const Value& value, const scene::SourceLoc& loc);

    // Builtins (BuiltinFunctions.cpp; the parsing of calls in ParserExpressions.cpp)
    /// defined(IDENTIFIER) | defined(ARRAY[i]...), after the name.
    Value parseDefinedCall(const Token& name);
    /// dimensions(ARRAY) | dimension_size(ARRAY, N), after the name.
    Value parseArrayQuery(const Token& name);
    /// trace(...) | inside(...) | min_extent(...) | max_extent(...), after the name
    /// (ParserGeometry.cpp).
    Value parseGeometryQuery(const Token& name);
    /// The value of a name POV-Ray 3.7 predeclares but lets a scene redeclare (clock_delta,
    /// frame_number, initial_clock, final_clock, initial_frame, final_frame, input_file_name;
    /// also tau, 2π, from later versions); nullopt for any other name.
    std::optional<Value> predeclaredValue(std::string_view name, const scene::SourceLoc& loc);
    /// One state per seed() call; a seed value is an index here (POV-Ray's stream handle).
    std::vector<std::uint32_t> _randomStreams;

    scene::SourceManager& _sources;
    scene::DiagnosticSink& _diagnostics;
    scene::SceneSink& _sink;
    ParseOptions _options;
    TokenStream _tokens;
    SymbolTable _symbols;
    scene::LanguageVersion _version;
    scene::GlobalSettings _globals;
    scene::Texture _defaultTexture;
    int _expressionDepth = 0;
    /// Inside a media density: `density_map` maps densities.
    int _densityDepth = 0;
    /// Token-frame depth and brace depth where each directive being read began (see
    /// directivesAllowed()).
    std::vector<std::pair<std::size_t, int>> _directiveFrames;
    /// '{' minus '}' consumed so far: inside an item's braces directives run again.
    int _braceDepth = 0;
    std::vector<Control> _controls;
    std::map<std::string, Macro, std::less<>> _macros;
    int _macroDepth = 0;
    /// Per macro call in progress: (parameter, the caller's identifier) for each argument that
    /// was a bare identifier. POV-Ray passes those by reference: what the macro leaves in the
    /// parameter is the identifier's value after the call.
    std::vector<std::vector<std::pair<std::string, std::string>>> _macroReferences;
    int _includeDepth = 0;
    /// Each file tokenized once, by path: includes inside loops are read once.
    std::map<std::string, std::shared_ptr<const std::vector<Token>>> _fileTokens;
    std::chrono::steady_clock::time_point _startTime = std::chrono::steady_clock::now();
    std::size_t _directiveCount = 0;
    std::map<std::string, OpenFile> _openFiles;
    /// Files #write made, by name: later #fopen read sees them; the disk is never written.
    std::map<std::string, std::string> _writtenFiles;
};

/// An image file's kind from its extension, lower case ("" without one).
std::string imageKindOf(const std::string& file);

} // namespace osgPov::sdl
