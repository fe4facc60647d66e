"""Tests of manip.spatial: REFERENCE chapter 2 (Craig ch. 2) worked numbers, closed forms,
round trips (hypothesis) and independent engines (scipy's Rotation, Pinocchio).

One file per module of :mod:`manip.spatial`; :mod:`spatial.helpers` holds the shared helpers
and hypothesis strategies."""
