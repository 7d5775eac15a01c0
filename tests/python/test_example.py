import os
import subprocess
import sys


def test_the_example_prints_the_learning_curve():
    script = os.path.join(os.environ["HDRL_EXAMPLES_DIR"], "train_bqhd.py")
    output = subprocess.run([sys.executable, script, "--episodes", "20"], check=True,
                            capture_output=True, text=True).stdout
    lines = output.splitlines()
    assert [line.split()[:2] for line in lines] == [["episode", "10"], ["episode", "20"]]
    assert all("20-episode average" in line for line in lines)
