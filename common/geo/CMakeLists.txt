# GGA decoding, the GPS quality filter and WGS84 <-> local east/north.
# GeographicLib stays inside local_frame.cpp (pimpl in local_frame.hpp).
umbra_add_stage(geo SOURCES nmea.cpp local_frame.cpp gps_filter.cpp
                DEPS umbra_core PRIVATE_DEPS umbra::geographiclib)
