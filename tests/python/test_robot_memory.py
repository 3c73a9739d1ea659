"""Arrays outlive their robot, and the batch calls let other Python threads run meanwhile."""

import gc
import threading
import time

import numpy as np

import kinelab


def test_arrays_and_results_outlive_their_robot():
    robot = kinelab.Robot("puma560")
    q = np.array([0.3, 0.8, -0.4, 0.5, 0.7, -0.2])
    poses = robot.fk(np.tile(q, (10, 1)))
    cloud = robot.workspace(n=5000)
    result = robot.ik(robot.fk(q))
    limits = robot.limits
    expected = (poses.copy(), cloud.copy(), [s.q.copy() for s in result], limits.copy())
    del robot
    gc.collect()
    _ = [np.ones(100000) for _ in range(20)]  # reuse what was freed, if anything was
    assert np.array_equal(poses, expected[0]) and np.array_equal(cloud, expected[1])
    assert all(np.array_equal(s.q, e) for s, e in zip(result, expected[2]))
    assert np.array_equal(limits, expected[3])
    assert cloud.base is not None, "the cloud is the library's own vector, handed over"


def test_a_batch_lets_another_thread_run():
    robot = kinelab.Robot("panda")
    Q = np.zeros((1_500_000, 7))
    inside = threading.Event()
    done = threading.Event()

    def work():
        inside.set()
        robot.fk(Q, threads=1)
        done.set()

    worker = threading.Thread(target=work)
    worker.start()
    inside.wait()
    time.sleep(0.005)  # the worker is in the call by now (it takes some 0.3 s on one core)
    counted = 0
    while not done.is_set():
        counted += 1
    worker.join()
    # With the lock held the loop could not run until the call returned: it would count 0 or 1.
    assert counted > 10_000, counted
