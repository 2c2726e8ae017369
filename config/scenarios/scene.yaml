# Does the scene decide the a-against-m comparison? The wall 2 (the calibrated scene of
# config/config.yaml), 4 and 6 module sizes wide, on the Lizard healthy and its 14 level-1
# sets, strategies r, a and m at the paper's settings (20 runs, K_max 150). Learning never
# reads the scene, so it runs once for the three scenes; each scene has its own evaluation.
# Run: snakemake scenarios --cores 2 --configfile config/scenarios/scene.yaml
# Outputs: results/comparisons/scene/{wall2,wall4,wall6}/, the comparison's summary.csv and
# comparison.png there (committed under docs/scenarios/scene/, numbers in docs/REPRODUCTION.md).
robots: [lizard]
failures: {levels: [0, 1], sample: null}
figures: {fig11: {lizard: "3"}}   # a level-1 row, so no set outside the study is learned
scenarios:
  wall2: {}
  wall4:
    scene:
      obstacles:
        - {x: 10.0, y: 0.0, length: 1.0, width: 4.0, height: 2.0}
  wall6:
    scene:
      obstacles:
        - {x: 10.0, y: 0.0, length: 1.0, width: 6.0, height: 2.0}
