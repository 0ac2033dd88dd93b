# A controller of its own on Boost.Asio (header-only); the parent project adds this directory.
find_package(Boost 1.74 REQUIRED)
add_executable(asio_controller asio_controller.cpp)
target_link_libraries(asio_controller PRIVATE Boost::headers Threads::Threads nlohmann_json::nlohmann_json)
