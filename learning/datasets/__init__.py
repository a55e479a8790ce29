"""Demonstrations in robomimic's HDF5 layout: written one section at a time, atomically."""

from learning.datasets.hdf5 import DemoWriter, read_demos

__all__ = ["DemoWriter", "read_demos"]
