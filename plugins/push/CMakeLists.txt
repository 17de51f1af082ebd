clutterplan_add_plugin(clutterplan_push NAME push SOURCES push.cpp)
