// SPDX-License-Identifier: MIT
// Uses the installed node kit: a material's StateSet and its program variant's defines.
#include <osgPovMaterial/MaterialLibrary>
#include <osgShadowExt/ShadowAtlas>

#include <iostream>

int main()
{
    osg::ref_ptr<osgPovMaterial::MaterialLibrary> lib = new osgPovMaterial::MaterialLibrary;
    osgPovMaterial::SceneShading shading;
    shading.lights.emplace_back();
    lib->createSceneStateSet(shading);
    osgPovMaterial::MaterialParams shiny;
    shiny.phong = 1.0f;
    const osg::StateSet* ss = lib->getOrCreateMaterialStateSet(shiny);
    osg::ref_ptr<osgShadowExt::ShadowAtlas> atlas = new osgShadowExt::ShadowAtlas;
    const bool ok = ss && ss->getDefineList().count("POV_PHONG") == 1 && atlas.valid();
    std::cout << (ok ? "consumer: ok" : "consumer: POV_PHONG missing") << '\n';
    return ok ? 0 : 1;
}
