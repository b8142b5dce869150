// SPDX-License-Identifier: MIT
#pragma once

namespace osgPov::scene
{

/// std::visit with one lambda per alternative: Overloaded{[](const Sphere&) {...}, ...}.
template <class... Ts> struct Overloaded : Ts...
{
    using Ts::operator()...;
};
template <class... Ts> Overloaded(Ts...) -> Overloaded<Ts...>;

} // namespace osgPov::scene
