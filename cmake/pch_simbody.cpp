// Translation unit that owns the precompiled Simbody.h (see cmake/Handexo.cmake).
