// SPDX-License-Identifier: MIT
#include <osgPovMaterial/ProgramStats>

#include <osg/Drawable>
#include <osg/NodeVisitor>
#include <osg/Program>
#include <osg/StateSet>

#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace osgPovMaterial
{

namespace
{

using DefineSet = std::set<std::pair<std::string, std::string>>;

/// Walks the graph keeping the program and defines in force, as OSG's state stack would.
class ProgramVariantCounter : public osg::NodeVisitor
{
public:
    ProgramVariantCounter() : osg::NodeVisitor(TRAVERSE_ALL_CHILDREN) { _stack.push_back({}); }

    void apply(osg::Node& node) override
    {
        push(node.getStateSet());
        traverse(node);
        _stack.pop_back();
    }

    void apply(osg::Drawable& drawable) override
    {
        push(drawable.getStateSet());
        const State& s = _stack.back();
        if (s.program)
        {
            variants.insert({s.program, s.defines});
        }
        _stack.pop_back();
    }

    std::set<std::pair<const osg::Program*, DefineSet>> variants;

private:
    struct State
    {
        const osg::Program* program = nullptr;
        DefineSet defines;
    };

    void push(const osg::StateSet* ss)
    {
        State s = _stack.back();
        if (ss)
        {
            if (const auto* p = dynamic_cast<const osg::Program*>(
                    ss->getAttribute(osg::StateAttribute::PROGRAM)))
            {
                s.program = p;
            }
            for (const auto& [name, value] : ss->getDefineList())
            {
                if (value.second & osg::StateAttribute::ON)
                {
                    s.defines.insert({name, value.first});
                }
            }
        }
        _stack.push_back(std::move(s));
    }

    std::vector<State> _stack;
};

} // namespace

std::size_t countProgramVariants(osg::Node& node)
{
    ProgramVariantCounter counter;
    node.accept(counter);
    return counter.variants.size();
}

std::vector<std::size_t> variantGlslBytes(osg::Node& node)
{
    ProgramVariantCounter counter;
    node.accept(counter);
    std::vector<std::size_t> sizes;
    for (const auto& [program, defines] : counter.variants)
    {
        const std::map<std::string, std::string> values(defines.begin(), defines.end());
        std::size_t bytes = 0;
        for (unsigned i = 0; i < program->getNumShaders(); ++i)
        {
            bytes += activeGlslBytes(program->getShader(i)->getShaderSource(), values);
        }
        sizes.push_back(bytes);
    }
    return sizes;
}

} // namespace osgPovMaterial
