"""The paper's experiment, apart from the library: ``reproduce`` runs Uniform, PSO and HPSO on
``Task.paper()`` with Table I's settings (``timejerk reproduce``), ``tables`` formats Table II
and the statistics over seeds. The library (``timejerk``) does not import this subpackage."""
