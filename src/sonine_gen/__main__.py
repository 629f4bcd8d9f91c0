from sonine_gen.cli import main

raise SystemExit(main())
