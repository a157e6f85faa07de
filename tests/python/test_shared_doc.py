"""Docstring parts written once (acoga._internal.shared_doc) and filled where a line names them."""
import inspect

import pytest

from acoga import indexes, plots
from acoga._internal import shared_doc


def test_a_part_line_becomes_the_part_indented_as_it():
    @shared_doc({"a": """
        a : int
            The a."""})
    def f() -> None:
        """Summary.

        Parameters
        ----------
        {a}
        """

    assert inspect.getdoc(f) == "Summary.\n\nParameters\n----------\na : int\n    The a."


def test_a_line_naming_no_part_is_an_error():
    def f() -> None:
        """Summary.

        {b}
        """

    with pytest.raises(KeyError, match="no docstring part 'b'"):
        shared_doc({"a": "x"})(f)


@pytest.mark.parametrize("function", [plots.plot_path, plots.plot_paths_grid, plots.plot_pheromone,
                                      plots.plot_evolution, plots.plot_distribution, indexes.run_measures,
                                      indexes.summarize])
def test_no_part_is_left_unfilled(function):
    doc = inspect.getdoc(function)
    assert "{" not in "".join(line for line in doc.splitlines() if line.strip().startswith("{"))
    assert "Returns\n-------" in doc
