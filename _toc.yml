# Chapters are numbered by the book (1, 2, ...; sections 3.1, 3.2, ...); the paper's own section
# numbers are given in each chapter's subtitle. Nomenclature and bibliography are unnumbered.
format: jb-book
root: intro
parts:
  - caption: Reference
    chapters:
      - file: chapters/nomenclature
  - caption: The report
    numbered: true
    chapters:
      - file: chapters/01_requirements
      - file: chapters/02_reference_pdm
      - file: chapters/03_piston_motors
      - file: chapters/04_control_volume
      - file: chapters/04a_verification
      - file: chapters/05_rotary_module
      - file: chapters/05a_drillstring
      - file: chapters/05b_assumptions
      - file: chapters/05c_rotary_losses_mud
      - file: chapters/06_conclusions
  - caption: Sources
    chapters:
      - file: chapters/bibliography
