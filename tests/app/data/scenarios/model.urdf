<!-- Not a robot: a file for scenario_test's path resolution (found next to tiles.yaml). -->
<robot name="fixture"/>
