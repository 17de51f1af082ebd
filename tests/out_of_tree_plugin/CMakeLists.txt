# A plugin project outside the clutterplan tree: the complete example of docs/plugins.md, built
# by the test plugins.out_of_tree against an installed clutterplan.
cmake_minimum_required(VERSION 3.22)
project(sample_plugin LANGUAGES CXX)

find_package(clutterplan 0.1 REQUIRED)

# Builds lib/clutterplan/plugins/clutterplan_sample_reject.so; installs it the same way.
clutterplan_add_plugin(sample_reject SOURCES sample_reject.cpp)
