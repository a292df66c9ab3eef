# Bullet (RRRT_WITH_BULLET): Debian's libbullet-dev ships a single- and a
# double-precision build side by side, and its CMake config sets only
# variables; rrrt takes the double-precision collision library (the rest of
# rrrt computes in double) by its full path, which the exported static
# targets then carry as a link-only dependency with no find step.
find_path(RRRT_BULLET_INCLUDE_DIR btBulletCollisionCommon.h PATH_SUFFIXES bullet REQUIRED)
find_library(RRRT_BULLET_COLLISION_LIBRARY NAMES BulletCollision-float64 REQUIRED)
find_library(RRRT_BULLET_LINEARMATH_LIBRARY NAMES LinearMath-float64 REQUIRED)
set(RRRT_BULLET_LIBRARIES ${RRRT_BULLET_COLLISION_LIBRARY} ${RRRT_BULLET_LINEARMATH_LIBRARY})
