"""Basin analysis from the adaptive octree (numpy in, dataclasses out; see docs/ANALYSIS.md).

Fractions with Monte-Carlo intervals, boundary dimension (box counting over octree levels and
the uncertainty exponent), basin entropy, the Wada grid test and parameter sweeps.
"""
from .dimension import Dimension, box_counting_dimension, box_counts, uncertainty_dimension
from .entropy import BasinEntropy, PairEntropy, basin_entropy
from .fractions import BasinFraction, Fractions, basin_fractions, binomial_interval
from .leafset import LeafSet
from .report import AnalysisReport, analyze
from .wada import WadaTriple, wada_test

__all__ = ["AnalysisReport", "BasinEntropy", "BasinFraction", "Dimension", "Fractions", "LeafSet", "PairEntropy",
           "WadaTriple",
           "analyze", "basin_entropy", "basin_fractions", "binomial_interval", "box_counting_dimension",
           "box_counts", "uncertainty_dimension", "wada_test"]
