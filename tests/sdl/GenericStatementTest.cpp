// SPDX-License-Identifier: MIT
// Tests for the SDL front end (#3); being written.
