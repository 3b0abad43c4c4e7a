# Chapters are numbered by the book (1, 2, ...; sections 3.1, 3.2, ...); the paper's own section
# numbers are given in each chapter's subtitle. Nomenclature and bibliography are unnumbered.
format: jb-book
root: intro
parts:
  - caption: Reference
    chapters:
      - file: chapters/nomenclature
      - file: chapters/glossary
      - file: downloads
  - caption: The report
    numbered: true
    chapters:
      - file: chapters/01_requirements
      - file: chapters/02_reference_pdm
      - file: chapters/03_piston_motors
      - file: chapters/04_control_volume
      - file: chapters/05_verification
      - file: chapters/06_rotary_module
      - file: chapters/07_drillstring
      - file: chapters/08_assumptions
      - file: chapters/09_rotary_losses_mud
      - file: chapters/10_conclusions
  - caption: Appendix
    chapters:
      - file: chapters/11_spec_sheets
  - caption: Sources
    chapters:
      - file: chapters/bibliography
