# SPDX-License-Identifier: MIT
# The SDL front end: lexer and interpreter, into the scene model. No OSG.
add_library(osgPov_sdl STATIC
    BuiltinFunctions.cpp
    ColorKeywords.cpp
    Lexer.cpp
    ParseLimits.cpp
    Parse.cpp
    Parser.cpp
    ParserDirectives.cpp
    FloatCache.cpp
    FloatExpression.cpp
    ParserFiles.cpp
    ParserFog.cpp
    ParserFunctions.cpp
    ParserExpressions.cpp
    ParserGeneric.cpp
    ParserGeometry.cpp
    ParserControl.cpp
    ParserMacros.cpp
    ParserMesh.cpp
    ParserObjects.cpp
    ParserShapes.cpp
    ParserText.cpp
    ParserStatements.cpp
    ParserNormals.cpp
    ParserPatterns.cpp
    ParserTextures.cpp
    SymbolTable.cpp
    TokenStream.cpp
    UserFunction.cpp)
target_link_libraries(osgPov_sdl PUBLIC osgPov_scene)
