#pragma once
// Symbol visibility: the framework is built with hidden visibility; everything a plugin or app may
// use is marked CLUTTERPLAN_API.
#if defined(CLUTTERPLAN_BUILDING_FRAMEWORK)
#define CLUTTERPLAN_API __attribute__((visibility("default")))
#else
#define CLUTTERPLAN_API __attribute__((visibility("default")))
#endif
