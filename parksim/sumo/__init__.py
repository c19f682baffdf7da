"""The SUMO backend: network generation, background traffic and the ego's controller.

``netgen`` builds a SUMO network from a lot's layout (one edge per graph node and heading),
``traffic`` runs the background cars, ``controller`` drives the ego through a planner, and
``episode`` turns one run into the same :class:`~parksim.record.EpisodeResult` as the graph
backend. Planners never import this package.
"""
